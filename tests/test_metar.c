/*
 * test_metar.c - cloud layers from METAR reports (module/src/weather/metar.c): real reports
 * decoded into the layers a pilot reading them expects, malformed reports refused with the
 * token named, and garbage (random bytes, megabyte strings, groups at their limits) answered
 * without a crash.
 *
 * Every report below is quoted as published; the comment above each says where. Station
 * elevations are the published aerodrome elevations, rounded to the metre, where we know them
 * (the aviationweather.gov records quoted in denismakhlin/denismakhlin.github.io carry theirs),
 * else 0, which makes the bases heights above the station. Expected thicknesses are either the
 * type's typical depth (overcast.h's table) or, where the next layer is closer, the distance
 * between the two bases less 100 m: UNDER(next, this), both in feet above the station.
 */
#include "check.h"
#include "weather/metar.h"
#include "weather/weather.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define FT(feet) ((feet) * 0.3048)
#define UNDER(next_ft, this_ft) (FT(next_ft) - FT(this_ft) - 100.0)

enum {
    CU = OVERCAST_CLOUD_CUMULUS,
    CB = OVERCAST_CLOUD_CUMULONIMBUS,
    ST = OVERCAST_CLOUD_STRATUS,
    SC = OVERCAST_CLOUD_STRATOCUMULUS,
    AC = OVERCAST_CLOUD_ALTOCUMULUS,
    AS = OVERCAST_CLOUD_ALTOSTRATUS,
    CI = OVERCAST_CLOUD_CIRRUS,
    CS = OVERCAST_CLOUD_CIRROSTRATUS
};

typedef struct want_layer {
    int type;
    double oktas;          /* coverage x 8 */
    double base_m;
    double thickness_m;
} want_layer;

typedef struct metar_case {
    const char *report;
    double elevation_m;
    int capacity;          /* 0 here means OVERCAST_MAX_LAYERS */
    int count;
    want_layer layers[OVERCAST_MAX_LAYERS];
    const char *note;      /* the message holds it */
} metar_case;

static const metar_case cases[] = {
    /* No cloud. */
    /* Texas A&M, "How to Decode PART of a METAR" (met.tamu.edu/class/wflm/metar_decode.htm). */
    {"KSBP 231447Z 00000KT 25SM SKC 05/04 A3027=", 65, 0, 0, {{0}}, "no cloud (SKC"},
    /* dixwx.com/wxdecoding.htm, METAR examples. */
    {"KMEM 230853Z AUTO 18014G18KT 10SM CLR 16/M02 A3008 RMK AO2 SLP117 T01561022 TSNO $",
     104, 0, 0, {{0}}, "no cloud"},
    /* nnaumenko/metafsimple test/integration_sky_condition_main.cpp (25 Jul 2020). */
    {"METAR EPKK 250200Z 23003KT 8000 NSC 14/13 Q1011=", 241, 0, 0, {{0}}, "no cloud"},
    /* ZippyNeuron/Metarwiz README. */
    {"METAR EGLC 221850Z AUTO 29005KT 9999 NCD 19/16 Q1022=", 6, 0, 0, {{0}}, "no cloud"},
    /* CRAN pmetar, metar_cloud_coverage examples (a feed's date stamp in front). */
    {"201711271930 METAR LEMD 271930Z 02002KT CAVOK 04/M03 Q1025", 610, 0, 0, {{0}}, "CAVOK"},
    /* metafsimple test/integration_metar_trends.cpp (18 Aug 2020): NCD, then an FM trend. */
    {"METAR YBCS 182300Z AUTO 28003KT 9999 // NCD 22/16 Q1012 FM0100 01009KT CAVOK=", 3, 0, 0,
     {{0}}, "ignored the FM trend"},
    /* uwszone.com, "How to report clouds in METAR": no day-time group, NSC, a TEMPO trend. */
    {"METAR LUDO 13007KT 3000 FU NSC 18/16 Q1011 TEMPO 3000", 0, 0, 0, {{0}},
     "ignored the TEMPO trend"},

    /* One layer. */
    /* pmetar examples. */
    {"EPWA 281830Z 18009KT 140V200 9999 SCT037 03/M01 Q1008 NOSIG", 110, 0, 1,
     {{CU, 3.5, 110 + FT(3700), 1500}}, "1 layer: SCT037 cumulus"},
    /* pmetar examples: a high broken layer; the remark CI5 (5 oktas of cirrus) agrees. */
    {"CYUL 281800Z 13008KT 30SM BKN240 01/M06 A3005 RMK CI5 SLP180", 36, 0, 1,
     {{CS, 6, 36 + FT(24000), 1000}}, NULL},
    /* aviationweather.gov record (denismakhlin weather-map/weatherinfous.js): fog deck. */
    {"KBLV 092246Z AUTO 13007KT 1 1/2SM BR OVC002 02/01 A3014 RMK AO2 VIS 1 1/2V3 CIG 001 "
     "RWY32R SLP214 $", 138, 0, 1, {{ST, 8, 138 + FT(200), 400}}, NULL},
    /* "Manual on METAR, TREND and TAF" (Slovenia, abcdocz.com/doc/1478896): fog, VV. */
    {"METAR LJLJ 280830Z VRB02KT 0300 R30/0600 FG VV001 05/05 Q1002 NOSIG=", 388, 0, 1,
     {{ST, 8, 388 + FT(100), 400}}, "VV001 stratus"},
    /* metafsimple sky condition tests (1 Aug 2020): one base not known. */
    {"RJOH 011500Z 18004KT 9999 FEW030 BKN/// 25/24 Q1012=", 0, 0, 1,
     {{CU, 1.5, FT(3000), 1500}}, "skipped BKN///: base not known"},

    /* Several layers. */
    /* The Slovenian manual's AUTO example: type not observed (///). */
    {"METAR LJLJ 280830Z AUTO 32008KT 9999 FEW030/// BKN050/// 17/13 Q1024 NOSIG=", 388, 0, 2,
     {{CU, 1.5, 388 + FT(3000), UNDER(5000, 3000)}, {SC, 6, 388 + FT(5000), 600}}, NULL},
    /* Texas A&M decoding page. */
    {"KPIT 211151Z 25009KT 1 1/2SM -SN FEW021 BKN027 OVC035 M12/M15 A3014 RMK A02 SLP236 "
     "8/546 P0000 60000 T11171150 11106 21131 51016=", 367, 0, 3,
     {{CU, 1.5, 367 + FT(2100), UNDER(2700, 2100)},
      {SC, 6, 367 + FT(2700), UNDER(3500, 2700)},
      {SC, 8, 367 + FT(3500), 600}}, NULL},
    /* aviationweather.gov record: FEW021 is 122 m below SCT025, which covers it. */
    {"KORL 092246Z 10009KT 10SM FEW021 SCT025 BKN043 22/19 A3004 RMK AO2 T02220189", 37, 0, 2,
     {{CU, 3.5, 37 + FT(2500), UNDER(4300, 2500)}, {SC, 6, 37 + FT(4300), 600}},
     "dropped FEW021: within 150 m of SCT025"},
    /* dixwx.com: a cumulonimbus in a thunderstorm at Albuquerque (5355 ft). */
    {"KABQ 100156Z 32010KT 280V340 10SM TS FEW033 BKN075CB OVC100 19/14 A2999 RMK AO2 "
     "TSB09RAB09E56 SLP085 FREQ LTGCCCGIC OHD TS OHD MOV NE MTN TOP OBSCD NE P0002 T01940144",
     1632, 0, 3,
     {{CU, 1.5, 1632 + FT(3300), UNDER(7500, 3300)},
      {CB, 6, 1632 + FT(7500), UNDER(10000, 7500)},
      {AS, 8, 1632 + FT(10000), 1500}}, "BKN075CB cumulonimbus"},
    /* pmetar examples: towering cumulus, a date stamp and COR in front. */
    {"202103251800 METAR COR NFTL 251800Z 00000KT SCT017TCU BKN290 25/25 Q1014", 0, 0, 2,
     {{CU, 3.5, FT(1700), 5000}, {CS, 6, FT(29000), 1000}}, NULL},
    /* metafsimple (1 Aug 2020): CB first, SCT017 30 m below it dropped. */
    {"METAR EIKN 011230Z 23010KT 190V270 9999 SCT017 FEW018CB SCT036 BKN096 14/11 Q1015 "
     "NOSIG=", 203, 0, 3,
     {{CB, 1.5, 203 + FT(1800), UNDER(3600, 1800)},
      {CU, 3.5, 203 + FT(3600), 1500},
      {AC, 6, 203 + FT(9600), 500}}, "dropped SCT017: within 150 m of FEW018CB"},
    /* lilopkins/metar-rs issue #16: a CB whose base is not known. */
    {"EDDK 021250Z AUTO 17014KT 150V220 9999 3000 SHRA BR FEW025 BKN042 BKN049 FEW///CB "
     "21/18 Q0992 TEMPO NSW", 92, 0, 3,
     {{CU, 1.5, 92 + FT(2500), UNDER(4200, 2500)},
      {SC, 6, 92 + FT(4200), UNDER(4900, 4200)},
      {SC, 6, 92 + FT(4900), 600}}, "skipped FEW///CB: base not known"},
    /* RISCfuture/SwiftMETAR issue #7 ("real METAR issues by the authorities"): a CB seen by
     * the automatic station without amount or height. */
    {"METAR EGLL 042350Z AUTO 35010KT 320V020 5000 -RADZ BKN008/// OVC015/// //////CB 06/04 "
     "Q0993 TEMPO 4000 RADZ", 25, 0, 2,
     {{ST, 6, 25 + FT(800), UNDER(1500, 800)}, {SC, 8, 25 + FT(1500), 600}},
     "skipped //////CB: amount and base not observed"},

    /* More than four groups. */
    /* SafranCassiopee/php-metar-decoder issue #24 (note the double space). */
    {"SPECI KADW 191705Z AUTO 27008KT 10SM -DZ FEW080 FEW110 FEW130 BKN150  BKN190 33/22 "
     "A2982 RMK AO2 DZB05 SLP102", 85, 0, 4,
     {{AC, 1.5, 85 + FT(8000), 500}, {AC, 1.5, 85 + FT(11000), 500},
      {AC, 6, 85 + FT(15000), 500}, {AC, 6, 85 + FT(19000), 500}},
     "dropped FEW130: at most 4 layers"},
    /* The same with room for two: the broken layers win. */
    {"SPECI KADW 191705Z AUTO 27008KT 10SM -DZ FEW080 FEW110 FEW130 BKN150  BKN190 33/22 "
     "A2982 RMK AO2 DZB05 SLP102", 85, 2, 2,
     {{AC, 6, 85 + FT(15000), 500}, {AC, 6, 85 + FT(19000), 500}},
     "dropped FEW080: capacity 2"},

    /* Remarks with cloud-like text. */
    /* US Navy P-304, "Sky Condition in METAR" (navyflightmanuals.tpub.com): fog over part of
     * the sky at the surface; the remark repeats SCT000 and BKN, which must not count. */
    {"METAR KNPA 082255Z 27004KT 7/8SM R04/4500FT DZ FG SCT000 BKN011 OVC380 19/18 A2997 RMK "
     "VIS1/2V1 CIG009V013 FG SCT000 BKN TOPS 027 SLP149", 9, 0, 3,
     {{ST, 3.5, 9, UNDER(1100, 0)}, {SC, 6, 9 + FT(1100), 600}, {CS, 8, 9 + FT(38000), 1000}},
     NULL},
    /* Unidata/MetPy issue #3809: "CB VC SW-VC NW" in the remarks. */
    {"KEWR 252303Z 18008KT 10SM -TSRA SCT060CB SCT080 BKN100 OVC200 17/13 A2948 RMK AO2 LTG "
     "DSNT SW-N TSB03 OCNL LTGIC VC SW-VC NW CB VC SW-VC NW MOV NE P0000 T01670133 $", 5, 0, 4,
     {{CB, 3.5, 5 + FT(6000), UNDER(8000, 6000)}, {AC, 3.5, 5 + FT(8000), 500},
      {AC, 6, 5 + FT(10000), 500}, {CS, 8, 5 + FT(20000), 1000}}, NULL},

    /* Trends with cloud groups. */
    /* PPRuNe, "TEMPO in a METAR" (pprune.org/archive/index.php/t-407020.html). */
    {"METAR LLBG 260650Z 23006KT 9999 SCT020TCU BKN050 OVC100 15/12 Q1005 RERA TEMPO "
     "24020G35KT 3000 TS SHRA SCT005CB=", 41, 0, 3,
     {{CU, 3.5, 41 + FT(2000), UNDER(5000, 2000)}, {SC, 6, 41 + FT(5000), 600},
      {AS, 8, 41 + FT(10000), 1500}}, "ignored the TEMPO trend"},
    /* php-metar-decoder issue #19: ///TCU, and a TEMPO with BKN013TCU. */
    {"LFRJ 240900Z AUTO 24005KT 9999 FEW011/// SCT039/// BKN054/// ///TCU 08/07 Q1012 TEMPO "
     "SHRA BKN013TCU", 0, 0, 3,
     {{CU, 1.5, FT(1100), UNDER(3900, 1100)}, {CU, 3.5, FT(3900), UNDER(5400, 3900)},
      {SC, 6, FT(5400), 600}}, "skipped ///TCU: amount and base not observed"},
    /* metafsimple trend tests (18 Aug 2020): BECMG TL0030 SCT010. */
    {"METAR ZBTJ 182330Z 03004MPS 360V060 9999 BKN006 OVC026 21/20 Q1009 BECMG TL0030 SCT010=",
     3, 0, 2, {{ST, 6, 3 + FT(600), 400}, {SC, 8, 3 + FT(2600), 600}},
     "ignored the BECMG trend"},
    /* metafsimple trend tests: a Vietnamese station (VVCI starts like a VV group). */
    {"METAR VVCI 182330Z 08004KT 9999 FEW020 SCT033 26/24 Q1004 TEMPO FM0000 4000 RA=", 0, 0, 2,
     {{CU, 1.5, FT(2000), UNDER(3300, 2000)}, {CU, 3.5, FT(3300), 1500}}, "TEMPO"},

    /* Groups that cannot be placed, and none at all. */
    /* metafsimple sky condition tests (4 Aug 2020). */
    {"METAR MGHT 041300Z 00000KT 0200 FG VV/// 15/15 APCH CLSD=", 0, 0, 0, {{0}},
     "skipped VV///: vertical visibility not measured"},
    /* metafsimple (1 Aug 2020): cloud at 2200 ft, amount not observed. */
    {"METAR RKJB 011500Z AUTO 18008KT 7000 ///022/// 27/26 Q1011=", 0, 0, 0, {{0}},
     "skipped ///022///: amount not observed"},
    /* skydivejkl/metar.js issue #7. */
    {"EFVA 171520Z AUTO 31010KT 270V340 9999 ////// 09/03 Q1009", 0, 0, 0, {{0}},
     "skipped //////: amount and base not observed"},
    /* php-metar-decoder issue #13: an AUTO report without any sky condition group. */
    {"PAWI 140753Z AUTO 08034G41KT 1/4SM SN FZFG M18/M21 A2951 RMK PK WND 08041/0752 SLP995 "
     "P0000 T11831206 TSNO $ VIA AUTODIAL", 0, 0, 0, {{0}}, "no sky condition groups"},
};

static void print_layers(const overcast_layer *l, int n)
{
    for (int i = 0; i < n; i++)
        printf("    %-14s %3.1f/8  base %7.1f m  top %7.1f m  (%6.1f m)\n",
               overcast_cloud_type_name(l[i].type), l[i].coverage * 8.0, l[i].base_m,
               l[i].base_m + l[i].thickness_m, l[i].thickness_m);
}

/* What every decoded set must be: checked, sorted, apart, wind and albedo left alone. */
static void check_invariants(const overcast_layer *l, int n)
{
    CHECK_EQ_INT(ovc_layers_check(l, n, NULL), OVERCAST_OK);
    for (int i = 0; i < n; i++) {
        CHECK(l[i].wind_speed_mps == 0.0 && l[i].wind_from_deg == 0.0);
        CHECK(l[i].albedo == 0.0 && l[i].given == 0 && l[i].extinction_per_m == 0.0);
        CHECK(l[i].thickness_m >= 50.0 - 1e-9);
        if (i + 1 < n) {
            CHECK(l[i].base_m < l[i + 1].base_m);
            double gap = l[i + 1].base_m - (l[i].base_m + l[i].thickness_m);
            CHECK(gap >= 100.0 - 1e-6 || fabs(l[i].thickness_m - 50.0) < 1e-9);
        }
    }
}

static void test_reports(void)
{
    printf("published reports (%zu cases):\n", sizeof cases / sizeof cases[0]);
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        const metar_case *k = &cases[c];
        overcast_layer out[OVERCAST_MAX_LAYERS];
        int count = -1;
        overcast_message msg = {{0}};
        int capacity = k->capacity ? k->capacity : OVERCAST_MAX_LAYERS;
        overcast_status s = overcast_layers_from_metar(k->report, k->elevation_m, out, capacity,
                                                       &count, &msg);
        printf("\n  %s\n  (station at %.0f m, capacity %d)\n", k->report, k->elevation_m,
               capacity);
        CHECK_EQ_INT(s, OVERCAST_OK);
        CHECK_EQ_INT(count, k->count);
        if (s != OVERCAST_OK || count != k->count) {
            printf("    -> %s\n", msg.text);
            continue;
        }
        print_layers(out, count);
        printf("    msg: %s\n", msg.text);
        check_invariants(out, count);
        for (int i = 0; i < count; i++) {
            CHECK_EQ_INT(out[i].type, k->layers[i].type);
            CHECK_NEAR(out[i].coverage * 8.0, k->layers[i].oktas, 1e-12);
            CHECK_NEAR(out[i].base_m, k->layers[i].base_m, 1e-6);
            CHECK_NEAR(out[i].thickness_m, k->layers[i].thickness_m, 1e-6);
            CHECK_CONTAINS(msg.text, overcast_cloud_type_name(out[i].type));
        }
        if (k->note)
            CHECK_CONTAINS(msg.text, k->note);
    }
}

static void expect_error(const char *report, overcast_status want, const char *text)
{
    overcast_layer out[OVERCAST_MAX_LAYERS];
    memset(out, 0x5a, sizeof out);
    overcast_layer before[OVERCAST_MAX_LAYERS];
    memcpy(before, out, sizeof out);
    int count = 7;
    overcast_message msg = {{0}};
    CHECK_EQ_INT(ovc_metar_layers(report, 0.0, out, OVERCAST_MAX_LAYERS, &count, &msg), want);
    CHECK_EQ_INT(count, 0);
    CHECK(memcmp(out, before, sizeof out) == 0); /* nothing written */
    CHECK_CONTAINS(msg.text, text);
    char shown[61] = "(NULL)";
    if (report) {
        size_t i = 0;
        for (; report[i] && i + 1 < sizeof shown; i++)
            shown[i] = (unsigned char)report[i] < 0x20 ? '.' : report[i];
        shown[i] = '\0';
    }
    printf("  %-60s -> %s\n", shown, msg.text);
}

/* Reports that start a group wrongly. Published reports with one group garbled, as a line
 * error would garble it, and one published mistake. */
static void test_malformed(void)
{
    printf("\nmalformed reports:\n");
    /* uwszone.com: "FEW025 FEW0030 is wrong". */
    expect_error("FEW025 FEW0030", OVERCAST_FORMAT_ERROR, "token 2 \"FEW0030\"");
    /* The Texas A&M KPIT report, BKN027 cut to BKN02. */
    expect_error("KPIT 211151Z 25009KT 1 1/2SM -SN FEW021 BKN02 OVC035 M12/M15 A3014 RMK A02",
                 OVERCAST_FORMAT_ERROR, "token 8 \"BKN02\"");
    /* The KBLV record, OVC002 with a digit too many. */
    expect_error("KBLV 092246Z AUTO 13007KT 1 1/2SM BR OVC0200 02/01 A3014 RMK AO2",
                 OVERCAST_FORMAT_ERROR, "token 8 \"OVC0200\"");
    /* The pmetar EPWA report, a letter in the height. */
    expect_error("EPWA 281830Z 18009KT 140V200 9999 SCT0A0 03/M01 Q1008 NOSIG",
                 OVERCAST_FORMAT_ERROR, "token 6 \"SCT0A0\"");
    /* The metafsimple LGTS report (FEW018CB), the height lost. */
    expect_error("METAR LGTS 011220Z 29013KT 9999 FEWCB 36/23 Q1007 NOSIG=",
                 OVERCAST_FORMAT_ERROR, "token 6 \"FEWCB\"");
    /* The Slovenian LJLJ fog report, VV001 cut to VV01. */
    expect_error("METAR LJLJ 280830Z VRB02KT 0300 R30/0600 FG VV01 05/05 Q1002 NOSIG=",
                 OVERCAST_FORMAT_ERROR, "token 8 \"VV01\"");
    /* A suffix that is no type, and clear-sky words with more after them. */
    expect_error("EGLL 011200Z 27015KT 9999 BKN020CU 12/08 Q1012", OVERCAST_FORMAT_ERROR,
                 "\"BKN020CU\"");
    expect_error("EGLL 011200Z 27015KT CAVOKX 12/08 Q1012", OVERCAST_FORMAT_ERROR, "\"CAVOKX\"");
    /* studylib.net "Key to TAF and METAR" (KPIT): a TAF is a forecast. */
    expect_error("TAF KPIT 091730Z 091818 15005KT 5SM HZ FEW020 WS010/31022KT FM1930 30015G25KT",
                 OVERCAST_FORMAT_ERROR, "TAF");
}

static void test_arguments(void)
{
    printf("\narguments:\n");
    overcast_layer out[OVERCAST_MAX_LAYERS];
    int count = 3;
    overcast_message msg = {{0}};
    const char *r = "EPWA 281830Z 18009KT 9999 SCT037 03/M01 Q1008";
    expect_error(NULL, OVERCAST_INVALID_ARGUMENT, "report is NULL");
    expect_error("", OVERCAST_INVALID_ARGUMENT, "report is empty");
    expect_error(" \t\r\n ", OVERCAST_INVALID_ARGUMENT, "report is empty");
    expect_error("=SCT037", OVERCAST_INVALID_ARGUMENT, "report is empty");
    CHECK_EQ_INT(ovc_metar_layers(r, 0.0, NULL, 4, &count, &msg), OVERCAST_INVALID_ARGUMENT);
    CHECK_CONTAINS(msg.text, "out is NULL");
    CHECK_EQ_INT(count, 0);
    CHECK_EQ_INT(ovc_metar_layers(r, 0.0, out, 4, NULL, &msg), OVERCAST_INVALID_ARGUMENT);
    CHECK_CONTAINS(msg.text, "count is NULL");
    CHECK_EQ_INT(ovc_metar_layers(r, 0.0, out, -1, &count, &msg), OVERCAST_INVALID_ARGUMENT);
    CHECK_CONTAINS(msg.text, "capacity = -1");
    CHECK_EQ_INT(ovc_metar_layers(r, NAN, out, 4, &count, &msg), OVERCAST_INVALID_ARGUMENT);
    CHECK_CONTAINS(msg.text, "station_elevation_m = nan");
    CHECK_EQ_INT(ovc_metar_layers(r, INFINITY, out, 4, &count, &msg),
                 OVERCAST_INVALID_ARGUMENT);
    CHECK_CONTAINS(msg.text, "station_elevation_m = inf");
    CHECK_EQ_INT(ovc_metar_layers(r, 9000.5, out, 4, &count, &msg), OVERCAST_INVALID_ARGUMENT);
    CHECK_EQ_INT(ovc_metar_layers(r, -500.5, out, 4, &count, &msg), OVERCAST_INVALID_ARGUMENT);
    /* msg may be NULL, failing or not. */
    CHECK_EQ_INT(ovc_metar_layers(r, 0.0, out, 4, &count, NULL), OVERCAST_OK);
    CHECK_EQ_INT(count, 1);
    CHECK_EQ_INT(ovc_metar_layers("SCT0A0", 0.0, out, 4, &count, NULL), OVERCAST_FORMAT_ERROR);
    /* Capacity 0 writes nothing and says what it dropped. */
    count = 9;
    CHECK_EQ_INT(ovc_metar_layers(r, 0.0, out, 0, &count, &msg), OVERCAST_OK);
    CHECK_EQ_INT(count, 0);
    CHECK_CONTAINS(msg.text, "dropped SCT037: capacity 0");
}

/* Groups at the limits of their fields and of Overcast's layers. */
static void test_limits(void)
{
    printf("\nlimits:\n");
    overcast_layer out[OVERCAST_MAX_LAYERS];
    int count = 0;
    overcast_message msg = {{0}};
    /* Constructed reports at one station (LLOV) that probe the edges of the code.
     * Base 000: at the station; the lowest station Overcast allows. */
    CHECK_EQ_INT(ovc_metar_layers("LLOV 011200Z VV000", -500.0, out, 4, &count, &msg),
                 OVERCAST_OK);
    CHECK_EQ_INT(count, 1);
    CHECK_NEAR(out[0].base_m, -500.0, 0.0);
    CHECK_EQ_INT(out[0].type, OVERCAST_CLOUD_STRATUS);
    /* 999 hundred feet is 30450 m: beyond the 20000 m a layer's base may have. */
    CHECK_EQ_INT(ovc_metar_layers("LLOV 011200Z FEW050 OVC999", 0.0, out, 4, &count, &msg),
                 OVERCAST_OK);
    CHECK_EQ_INT(count, 1);
    CHECK_CONTAINS(msg.text, "skipped OVC999: base 30450 m");
    printf("  %s\n", msg.text);
    /* From the highest station: FEW360 is at 19972.8 m, FEW370 at 20277.6 m. A CB up there
     * ends at the 25000 m the layers end at. */
    CHECK_EQ_INT(ovc_metar_layers("LLOV 011200Z FEW360CB FEW370", 9000.0, out, 4, &count, &msg),
                 OVERCAST_OK);
    CHECK_EQ_INT(count, 1);
    CHECK_NEAR(out[0].base_m, 9000.0 + FT(36000), 1e-6);
    CHECK_NEAR(out[0].base_m + out[0].thickness_m, 25000.0, 1e-6);
    CHECK_CONTAINS(msg.text, "skipped FEW370");
    check_invariants(out, count);
    /* Bases 100 ft apart, 30 m: only one layer, the larger amount. */
    CHECK_EQ_INT(ovc_metar_layers("LLOV 011200Z FEW010 SCT011 BKN012 OVC013", 0.0, out, 4,
                                  &count, &msg), OVERCAST_OK);
    CHECK_EQ_INT(count, 1);
    CHECK_EQ_INT(out[0].type, OVERCAST_CLOUD_STRATOCUMULUS);
    CHECK_NEAR(out[0].coverage, 1.0, 0.0);
    printf("  %s\n", msg.text);
    /* Bases exactly 150 m apart... 500 ft is 152.4 m: both kept, 52.4 m and 100 m apart. */
    CHECK_EQ_INT(ovc_metar_layers("LLOV 011200Z BKN010 BKN015", 0.0, out, 4, &count, &msg),
                 OVERCAST_OK);
    CHECK_EQ_INT(count, 2);
    CHECK_NEAR(out[0].thickness_m, FT(500) - 100.0, 1e-9);
    check_invariants(out, count);
    /* 16 cloud groups are read; a 17th is not a METAR. */
    char many[512] = "LLOV 011200Z";
    for (int i = 0; i < 16; i++) {
        char g[16];
        snprintf(g, sizeof g, " FEW%03d", 10 + 10 * i);
        strcat(many, g);
    }
    CHECK_EQ_INT(ovc_metar_layers(many, 0.0, out, 4, &count, &msg), OVERCAST_OK);
    CHECK_EQ_INT(count, 4);
    check_invariants(out, count);
    strcat(many, " FEW999");
    CHECK_EQ_INT(ovc_metar_layers(many, 0.0, out, 4, &count, &msg), OVERCAST_FORMAT_ERROR);
    CHECK_CONTAINS(msg.text, "more than 16 cloud groups");
    /* '=' ends the report: what follows (a second report) is not read. */
    CHECK_EQ_INT(ovc_metar_layers("LLOV 011200Z FEW020= LLBG 011200Z OVC005", 0.0, out, 4,
                                  &count, &msg), OVERCAST_OK);
    CHECK_EQ_INT(count, 1);
    CHECK_EQ_INT(out[0].type, OVERCAST_CLOUD_CUMULUS);
}

/* A small deterministic generator (Numerical Recipes' LCG), so failures reproduce. */
static uint32_t lcg_state = 12345u;
static uint32_t lcg(void)
{
    lcg_state = lcg_state * 1664525u + 1013904223u;
    return lcg_state >> 8;
}

/* Whatever the input: a known status, a terminated message, layers that pass the checks. */
static int garbage_ok(const char *report, double elevation_m)
{
    overcast_layer out[OVERCAST_MAX_LAYERS];
    int count = -1;
    overcast_message msg;
    memset(msg.text, 'x', sizeof msg.text);
    overcast_status s = ovc_metar_layers(report, elevation_m, out, OVERCAST_MAX_LAYERS, &count,
                                         &msg);
    bool terminated = memchr(msg.text, '\0', sizeof msg.text) != NULL;
    if (!terminated || msg.text[0] == '\0')
        return 0;
    if (s == OVERCAST_OK)
        return count >= 0 && count <= OVERCAST_MAX_LAYERS &&
               ovc_layers_check(out, count, NULL) == OVERCAST_OK;
    return count == 0 && (s == OVERCAST_FORMAT_ERROR || s == OVERCAST_INVALID_ARGUMENT);
}

static void test_garbage(void)
{
    printf("\ngarbage:\n");
    static char buf[4096];
    int bad = 0, runs = 0;
    /* Random bytes (all but NUL). */
    for (int r = 0; r < 20000; r++, runs++) {
        size_t n = lcg() % 300;
        for (size_t i = 0; i < n; i++)
            buf[i] = (char)(1 + lcg() % 255);
        buf[n] = '\0';
        bad += !garbage_ok(buf, (double)(lcg() % 9000));
    }
    /* Token soup from the grammar's own pieces, so the deep paths are reached. */
    static const char *const parts[] = {
        "FEW", "SCT", "BKN", "OVC", "VV", "///", "//", "CB", "TCU", "0", "1", "5", "9", "00",
        "999", " ", " ", " ", " ", "RMK", "TEMPO", "BECMG", "NOSIG", "FM12", "PROB30", "=",
        "Z", "011200Z", "SKC", "CAVOK", "NCD", "TAF", "METAR", "\t", "\n", "A", "Q1013"};
    for (int r = 0; r < 50000; r++, runs++) {
        size_t n = 0;
        int pieces = (int)(lcg() % 40);
        for (int i = 0; i < pieces; i++) {
            const char *p = parts[lcg() % (sizeof parts / sizeof parts[0])];
            size_t l = strlen(p);
            if (n + l + 1 >= sizeof buf)
                break;
            memcpy(buf + n, p, l);
            n += l;
        }
        buf[n] = '\0';
        bad += !garbage_ok(buf, (double)(lcg() % 9000));
    }
    printf("  %d random reports, %d answered wrongly\n", runs, bad);
    CHECK_EQ_INT(bad, 0);

    /* A megabyte: one token, a megabyte of groups, a group a megabyte long. */
    size_t big = 1u << 20;
    char *s = malloc(big + 1);
    CHECK(s != NULL);
    if (!s)
        return;
    overcast_layer out[OVERCAST_MAX_LAYERS];
    int count = 0;
    overcast_message msg = {{0}};
    memset(s, 'A', big);
    s[big] = '\0';
    CHECK_EQ_INT(ovc_metar_layers(s, 0.0, out, 4, &count, &msg), OVERCAST_OK);
    CHECK_EQ_INT(count, 0);
    CHECK_CONTAINS(msg.text, "no sky condition groups");
    for (size_t i = 0; i + 7 <= big; i += 7)
        memcpy(s + i, "FEW020 ", 7);
    CHECK_EQ_INT(ovc_metar_layers(s, 0.0, out, 4, &count, &msg), OVERCAST_FORMAT_ERROR);
    CHECK_CONTAINS(msg.text, "more than 16 cloud groups");
    memset(s, '0', big);
    memcpy(s, "LLOV 011200Z BKN", 16);
    CHECK_EQ_INT(ovc_metar_layers(s, 0.0, out, 4, &count, &msg), OVERCAST_FORMAT_ERROR);
    CHECK_CONTAINS(msg.text, "bytes)");
    CHECK(strlen(msg.text) < sizeof msg.text);
    printf("  %s\n", msg.text);
    /* Unprintable bytes in a malformed token are shown escaped. */
    CHECK_EQ_INT(ovc_metar_layers("LLOV 011200Z SCT\x01\xff" "0", 0.0, out, 4, &count, &msg),
                 OVERCAST_FORMAT_ERROR);
    CHECK_CONTAINS(msg.text, "SCT\\x01\\xff0");
    free(s);
}

int main(void)
{
    test_reports();
    test_malformed();
    test_arguments();
    test_limits();
    test_garbage();
    return check_summary("test_metar");
}
