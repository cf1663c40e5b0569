/*
 * metar.c - cloud layers from the sky condition of a METAR; see metar.h, and overcast.h
 * (overcast_layers_from_metar) for the contract and the mapping table.
 *
 * Reading. The report is split at whitespace and ends at '='. Sky groups are looked for after
 * the day-time group (ddhhmmZ), or, in a report without one, after a leading METAR, SPECI,
 * COR or AUTO and the station identifier, so that a station identifier that starts like a
 * group (Vietnam's VVxx, Chile's SCTx) is never read as one. The observation ends at RMK and
 * at the first trend (TEMPO, BECMG, NOSIG, INTER, PROBnn, FMnnnn): remarks and forecasts may
 * hold cloud groups too, but not observed ones. Groups, as WMO-No. 306 (FM 15 METAR) and the
 * US Federal Meteorological Handbook No. 1 code them:
 *
 *   FEW|SCT|BKN|OVC ddd|/// [CB|TCU|///]     a layer; base in hundreds of feet above the
 *                                           station, /// unknown; type CB, TCU, /// unknown
 *   VV ddd|///                              sky obscured: vertical visibility
 *   /// ddd|/// [CB|TCU|///], ///CB, ///TCU   amount not observed (automatic stations)
 *   SKC CLR NSC NCD CAVOK                   no cloud (CAVOK: none below 5000 ft, no CB/TCU)
 *
 * A token that starts with a group's letters but is none of these is a format error; a group
 * that cannot be placed (amount or base unknown, base beyond Overcast's range) is skipped and
 * said so in the message.
 *
 * Amounts: ICAO Annex 3 / WMO-No. 306 code FEW as 1-2 oktas, SCT 3-4, BKN 5-7, OVC 8; a layer
 * takes the middle of its range. (In US reports an upper layer's amount also counts the
 * layers below it, the summation principle, so upper layers may come out too dense; the
 * report does not say how much of it is their own.)
 */
#include "weather/metar.h"

#include "weather/weather.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define METAR_FOOT_M 0.3048

/* What ovc_layers_check allows: bases up to 20000 m, tops up to 25000 m. */
#define METAR_BASE_MAX_M 20000.0
#define METAR_TOP_MAX_M 25000.0

/* Layers are separated: a layer ends at least METAR_GAP_M below the next one's base and is
 * never thinner than METAR_MIN_THICKNESS_M, so groups whose bases are closer than the two
 * together (FEW016 BKN018: 61 m) cannot both be layers, and the one ranked lower is dropped
 * (the other's depth covers it). */
#define METAR_GAP_M 100.0
#define METAR_MIN_THICKNESS_M 50.0
#define METAR_MIN_SEPARATION_M (METAR_GAP_M + METAR_MIN_THICKNESS_M)

/*
 * Type by base height above the station, for groups without CB or TCU. The heights are the
 * WMO International Cloud Atlas's étages (WMO-No. 407, 2017 edition): the low étage reaches
 * from the surface to 2 km at every latitude; the middle étage from 2 km to 4 km (polar),
 * 7 km (temperate) or 8 km (tropical); the high étage starts at 3, 5 or 6 km. 6 km is the high
 * étage's base in the tropics and lies inside the temperate overlap of middle and high, so
 * cirriform clouds are never placed where the atlas has only middle clouds. Within an étage
 * the amount decides between the heaped and the layered genus: cloud within 300 m (1000 ft)
 * of the ground is stratus whatever its amount (the lifted condensation level of fair-weather
 * cumulus is higher; FEW003 is stratus fractus or fog patches, SCT000 fog over part of the
 * sky); above, scattered low cloud is fair-weather cumulus and a broken or overcast deck
 * stratocumulus; middle cloud is altocumulus unless it covers the sky (altostratus); high
 * cloud is cirrus, or cirrostratus once it is broken.
 */
#define METAR_LOW_TOP_M 2000.0
#define METAR_MIDDLE_TOP_M 6000.0
#define METAR_STRATUS_TOP_M 300.0

/*
 * Typical depths, metres: round values inside the ranges meteorology texts give for each
 * genus (e.g. Wallace & Hobbs, Atmospheric Science, 2nd ed., 2006, ch. 6; Houze, Cloud
 * Dynamics, 2nd ed., 2014): stratus and stratocumulus decks a few hundred metres, fair-weather
 * cumulus 1-2 km, towering cumulus (congestus) several km, cumulonimbus up to the tropopause
 * (8 km from a low base reaches 9-10 km), altocumulus sheets a few hundred metres,
 * altostratus 1-2 km, cirrus bands about half a kilometre, cirrostratus sheets about one.
 */
#define METAR_DEPTH_TCU_M 5000.0

static double typical_depth_m(overcast_cloud_type type)
{
    switch (type) {
    case OVERCAST_CLOUD_CUMULONIMBUS: return 8000.0;
    case OVERCAST_CLOUD_CUMULUS: return 1500.0;
    case OVERCAST_CLOUD_STRATUS: return 400.0;
    case OVERCAST_CLOUD_STRATOCUMULUS: return 600.0;
    case OVERCAST_CLOUD_ALTOCUMULUS: return 500.0;
    case OVERCAST_CLOUD_ALTOSTRATUS: return 1500.0;
    case OVERCAST_CLOUD_CIRROSTRATUS: return 1000.0;
    default: return 500.0; /* cirrus; the other types are never chosen here */
    }
}

typedef enum metar_amount {
    AMOUNT_FEW,
    AMOUNT_SCT,
    AMOUNT_BKN,
    AMOUNT_OVC,
    AMOUNT_VV
} metar_amount;

/* Oktas / 8 at the middle of each amount's range; VV is a sky hidden from horizon to horizon. */
static const double amount_coverage[] = {1.5 / 8.0, 3.5 / 8.0, 6.0 / 8.0, 1.0, 1.0};
static const char *const amount_code[] = {"FEW", "SCT", "BKN", "OVC", "VV"};

typedef enum metar_suffix {
    SUFFIX_NONE,
    SUFFIX_CB,
    SUFFIX_TCU
} metar_suffix;

/* A sky condition group of the report that can be placed. */
typedef struct metar_group {
    char code[12];              /* as written, e.g. "BKN020CB" */
    int index;                  /* position among the report's groups */
    metar_amount amount;
    metar_suffix suffix;
    double height_m;            /* base above the station */
    overcast_cloud_type type;
    double coverage;
} metar_group;

/* ---- messages ---------------------------------------------------------------------------- */

/* A message built in pieces; pieces that do not fit are cut, never overflowed. */
typedef struct metar_text {
    overcast_message m;
    size_t len;
} metar_text;

static void text_add(metar_text *t, const char *fmt, ...) OVC_PRINTF(2, 3);

static void text_add(metar_text *t, const char *fmt, ...)
{
    size_t room = sizeof t->m.text - t->len;
    if (room <= 1)
        return;
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(t->m.text + t->len, room, fmt, ap);
    va_end(ap);
    if (n > 0)
        t->len += (size_t)n < room ? (size_t)n : room - 1;
}

/* A note after the summary, separated by "; ". */
static void text_note(metar_text *t, const char *fmt, ...) OVC_PRINTF(2, 3);

static void text_note(metar_text *t, const char *fmt, ...)
{
    char piece[256];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(piece, sizeof piece, fmt, ap);
    va_end(ap);
    text_add(t, "%s%s", t->len ? "; " : "", piece);
}

/* A token as a message may show it: at most 24 bytes, unprintable bytes as \xNN. */
#define METAR_SHOWN_MAX 160
static void token_show(const char *s, size_t len, char out[METAR_SHOWN_MAX])
{
    size_t o = 0;
    size_t shown = len < 24 ? len : 24;
    for (size_t i = 0; i < shown; i++) {
        unsigned char c = (unsigned char)s[i];
        if (c >= 0x20 && c < 0x7f && c != '"' && c != '\\')
            out[o++] = (char)c;
        else
            o += (size_t)snprintf(out + o, METAR_SHOWN_MAX - o, "\\x%02x", c);
    }
    if (shown < len)
        snprintf(out + o, METAR_SHOWN_MAX - o, "... (%zu bytes)", len);
    else
        out[o] = '\0';
}

/* ---- tokens ------------------------------------------------------------------------------ */

typedef struct metar_token {
    const char *s;
    size_t len;
} metar_token;

static bool is_blank(char c)
{
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}

/* The next token at or after *p; false at the end of the report ('\0' or '='). */
static bool token_next(const char **p, metar_token *t)
{
    const char *s = *p;
    while (is_blank(*s))
        s++;
    if (*s == '\0' || *s == '=')
        return false;
    const char *e = s;
    while (*e != '\0' && *e != '=' && !is_blank(*e))
        e++;
    t->s = s;
    t->len = (size_t)(e - s);
    *p = e;
    return true;
}

static bool token_is(metar_token t, const char *word)
{
    return t.len == strlen(word) && memcmp(t.s, word, t.len) == 0;
}

static bool token_starts(metar_token t, const char *prefix)
{
    size_t n = strlen(prefix);
    return t.len >= n && memcmp(t.s, prefix, n) == 0;
}

static bool all_digits(const char *s, size_t n)
{
    for (size_t i = 0; i < n; i++)
        if (s[i] < '0' || s[i] > '9')
            return false;
    return true;
}

static bool all_slashes(const char *s, size_t n)
{
    for (size_t i = 0; i < n; i++)
        if (s[i] != '/')
            return false;
    return true;
}

/* ddhhmmZ */
static bool is_time_group(metar_token t)
{
    return t.len == 7 && all_digits(t.s, 6) && t.s[6] == 'Z';
}

/* The trend that ends the observation, or NULL. */
static const char *trend_name(metar_token t)
{
    static const char *const words[] = {"TEMPO", "BECMG", "NOSIG", "INTER"};
    for (size_t i = 0; i < sizeof words / sizeof words[0]; i++)
        if (token_is(t, words[i]))
            return words[i];
    if (token_starts(t, "PROB"))
        return "PROB";
    if (t.len > 2 && token_starts(t, "FM") && all_digits(t.s + 2, t.len - 2))
        return "FM";
    return NULL;
}

/* ---- groups ------------------------------------------------------------------------------ */

typedef enum metar_kind {
    KIND_OTHER,         /* not a sky condition group: skipped */
    KIND_LAYER,         /* a group that can be placed */
    KIND_CLEAR,         /* SKC, CLR, NSC, NCD, CAVOK */
    KIND_UNPLACED,      /* a group whose amount or base is not known */
    KIND_MALFORMED      /* starts like a group but is none */
} metar_kind;

/* The optional type after a height: CB, TCU or /// (not known, read as none). */
static bool read_suffix(const char *s, size_t n, metar_suffix *out)
{
    *out = SUFFIX_NONE;
    if (n == 0 || (n == 3 && all_slashes(s, 3)))
        return true;
    if (n == 2 && memcmp(s, "CB", 2) == 0) {
        *out = SUFFIX_CB;
        return true;
    }
    if (n == 3 && memcmp(s, "TCU", 3) == 0) {
        *out = SUFFIX_TCU;
        return true;
    }
    return false;
}

/* What a token is; for KIND_LAYER fills `g` (but its type and coverage), for KIND_UNPLACED
 * sets *why. */
static metar_kind classify_token(metar_token t, metar_group *g, const char **why)
{
    static const char *const clear[] = {"SKC", "CLR", "NSC", "NCD", "CAVOK"};
    for (size_t i = 0; i < sizeof clear / sizeof clear[0]; i++) {
        if (token_is(t, clear[i]))
            return KIND_CLEAR;
        if (token_starts(t, clear[i]))
            return KIND_MALFORMED;
    }
    metar_suffix suffix;
    /* Amount not observed: ///ddd, //////, each with a type or not, ///CB, ///TCU. */
    if (token_starts(t, "///")) {
        if (t.len >= 6 && (all_digits(t.s + 3, 3) || all_slashes(t.s + 3, 3)) &&
            read_suffix(t.s + 6, t.len - 6, &suffix)) {
            *why = all_digits(t.s + 3, 3) ? "amount not observed" : "amount and base not observed";
            return KIND_UNPLACED;
        }
        if (read_suffix(t.s + 3, t.len - 3, &suffix) && suffix != SUFFIX_NONE) {
            *why = "amount and base not observed";
            return KIND_UNPLACED;
        }
        return KIND_OTHER; /* another group's missing value (wind, visibility, weather) */
    }
    int amount = -1;
    for (int a = AMOUNT_FEW; a <= AMOUNT_VV; a++)
        if (token_starts(t, amount_code[a]))
            amount = a;
    if (amount < 0)
        return KIND_OTHER;
    size_t at = strlen(amount_code[amount]);
    if (t.len < at + 3)
        return KIND_MALFORMED;
    bool digits = all_digits(t.s + at, 3), unknown = all_slashes(t.s + at, 3);
    if (!digits && !unknown)
        return KIND_MALFORMED;
    if (amount == AMOUNT_VV) {
        if (t.len != at + 3)
            return KIND_MALFORMED;
        suffix = SUFFIX_NONE;
    } else if (!read_suffix(t.s + at + 3, t.len - at - 3, &suffix)) {
        return KIND_MALFORMED;
    }
    if (unknown) {
        *why = amount == AMOUNT_VV ? "vertical visibility not measured" : "base not known";
        return KIND_UNPLACED;
    }
    memcpy(g->code, t.s, t.len); /* at most 9 bytes: FEW + ddd + TCU */
    g->code[t.len] = '\0';
    g->amount = (metar_amount)amount;
    g->suffix = suffix;
    g->height_m = ((t.s[at] - '0') * 100 + (t.s[at + 1] - '0') * 10 + (t.s[at + 2] - '0')) *
                  100.0 * METAR_FOOT_M;
    return KIND_LAYER;
}

static overcast_cloud_type group_type(const metar_group *g)
{
    if (g->suffix == SUFFIX_CB)
        return OVERCAST_CLOUD_CUMULONIMBUS;
    if (g->suffix == SUFFIX_TCU)
        return OVERCAST_CLOUD_CUMULUS;
    if (g->amount == AMOUNT_VV)
        return OVERCAST_CLOUD_STRATUS;
    if (g->height_m < METAR_STRATUS_TOP_M)
        return OVERCAST_CLOUD_STRATUS;
    if (g->height_m < METAR_LOW_TOP_M)
        return g->amount <= AMOUNT_SCT ? OVERCAST_CLOUD_CUMULUS : OVERCAST_CLOUD_STRATOCUMULUS;
    if (g->height_m < METAR_MIDDLE_TOP_M)
        return g->amount == AMOUNT_OVC ? OVERCAST_CLOUD_ALTOSTRATUS : OVERCAST_CLOUD_ALTOCUMULUS;
    return g->amount <= AMOUNT_SCT ? OVERCAST_CLOUD_CIRRUS : OVERCAST_CLOUD_CIRROSTRATUS;
}

/* The genus names of overcast_cloud_type_name, for the types chosen here: weather/ sits below
 * model/ (which names the types) and does not call up into it. */
static const char *type_word(overcast_cloud_type type)
{
    switch (type) {
    case OVERCAST_CLOUD_CUMULONIMBUS: return "cumulonimbus";
    case OVERCAST_CLOUD_CUMULUS: return "cumulus";
    case OVERCAST_CLOUD_STRATUS: return "stratus";
    case OVERCAST_CLOUD_STRATOCUMULUS: return "stratocumulus";
    case OVERCAST_CLOUD_ALTOCUMULUS: return "altocumulus";
    case OVERCAST_CLOUD_ALTOSTRATUS: return "altostratus";
    case OVERCAST_CLOUD_CIRROSTRATUS: return "cirrostratus";
    default: return "cirrus";
    }
}

static double group_depth_m(const metar_group *g)
{
    return g->suffix == SUFFIX_TCU ? METAR_DEPTH_TCU_M : typical_depth_m(g->type);
}

/* Which groups become layers first: CB and TCU, then the larger amount, then the lower base,
 * then the earlier group. */
static bool ranks_before(const metar_group *a, const metar_group *b)
{
    bool ca = a->suffix != SUFFIX_NONE, cb = b->suffix != SUFFIX_NONE;
    if (ca != cb)
        return ca;
    if (a->coverage != b->coverage)
        return a->coverage > b->coverage;
    if (a->height_m != b->height_m)
        return a->height_m < b->height_m;
    return a->index < b->index;
}

/* ---- the report -------------------------------------------------------------------------- */

/* A station identifier: four letters or digits, the first a letter (ICAO location indicator). */
static bool is_station(metar_token t)
{
    if (t.len != 4 || t.s[0] < 'A' || t.s[0] > 'Z')
        return false;
    for (size_t i = 1; i < 4; i++)
        if (!((t.s[i] >= 'A' && t.s[i] <= 'Z') || (t.s[i] >= '0' && t.s[i] <= '9')))
            return false;
    return true;
}

/* Moves *p past the report's heading (type, station, day and time), counting its tokens in
 * *tokens: up to the day-time group where there is one, else past a leading METAR, SPECI,
 * COR or AUTO and a station identifier. Fails for an empty report and for a TAF. */
static overcast_status skip_heading(const char **p, int *tokens, overcast_message *msg)
{
    const char *s = *p;
    metar_token t;
    if (!token_next(&s, &t))
        return ovc_message_set(msg, OVERCAST_INVALID_ARGUMENT, "report is empty");
    int n = 0;
    s = *p;
    while (token_next(&s, &t) && !token_is(t, "RMK")) {
        n++;
        if (token_is(t, "TAF"))
            return ovc_message_set(msg, OVERCAST_FORMAT_ERROR,
                                   "report is a TAF (a forecast): give a METAR or SPECI");
        if (is_time_group(t)) {
            *p = s;
            *tokens = n;
            return OVERCAST_OK;
        }
    }
    n = 0;
    s = *p;
    const char *before = s;
    while (token_next(&s, &t)) {
        if (is_station(t)) {
            before = s;
            n++;
            break;
        }
        if (!token_is(t, "METAR") && !token_is(t, "SPECI") && !token_is(t, "COR") &&
            !token_is(t, "AUTO"))
            break;
        before = s;
        n++;
    }
    *p = before;
    *tokens = n;
    return OVERCAST_OK;
}

overcast_status ovc_metar_layers(const char *report, double station_elevation_m,
                                 overcast_layer *out, int capacity, int *count,
                                 overcast_message *msg)
{
    if (count)
        *count = 0;
    if (!report)
        return ovc_message_set(msg, OVERCAST_INVALID_ARGUMENT, "report is NULL");
    if (!out)
        return ovc_message_set(msg, OVERCAST_INVALID_ARGUMENT, "out is NULL");
    if (!count)
        return ovc_message_set(msg, OVERCAST_INVALID_ARGUMENT, "count is NULL");
    if (capacity < 0)
        return ovc_message_set(msg, OVERCAST_INVALID_ARGUMENT,
                               "capacity = %d: must be >= 0", capacity);
    if (!(station_elevation_m >= -500.0 && station_elevation_m <= 9000.0))
        return ovc_message_set(msg, OVERCAST_INVALID_ARGUMENT,
                               "station_elevation_m = %g: must be -500..9000 m",
                               station_elevation_m);

    const char *p = report;
    int index = 0;
    overcast_status s = skip_heading(&p, &index, msg);
    if (s != OVERCAST_OK)
        return s;

    /* The observation's sky groups. */
    metar_group groups[OVC_METAR_MAX_GROUPS];
    int n_groups = 0, n_sky = 0;
    metar_text notes = {{{0}}, 0};
    const char *clear = NULL;
    metar_token t;
    while (token_next(&p, &t)) {
        index++;
        if (token_is(t, "RMK"))
            break;
        const char *trend = trend_name(t);
        if (trend) {
            if (strcmp(trend, "NOSIG") != 0)
                text_note(&notes, "ignored the %s trend (a forecast)", trend);
            break;
        }
        metar_group g;
        const char *why = "";
        char shown[METAR_SHOWN_MAX];
        metar_kind kind = classify_token(t, &g, &why);
        if (kind == KIND_OTHER)
            continue;
        token_show(t.s, t.len, shown);
        if (kind == KIND_MALFORMED)
            return ovc_message_set(msg, OVERCAST_FORMAT_ERROR,
                                   "token %d \"%s\": not a sky condition group (FEW, SCT, "
                                   "BKN or OVC + 3 digits or ///, then CB, TCU, /// or "
                                   "nothing; VV + 3 digits or ///; SKC, CLR, NSC, NCD, CAVOK)",
                                   index, shown);
        n_sky++;
        if (kind == KIND_CLEAR) {
            if (!clear)
                clear = token_is(t, "CAVOK") ? "CAVOK" : "SKC";
            continue;
        }
        if (kind == KIND_UNPLACED) {
            text_note(&notes, "skipped %s: %s", shown, why);
            continue;
        }
        if (n_groups == OVC_METAR_MAX_GROUPS)
            return ovc_message_set(msg, OVERCAST_FORMAT_ERROR,
                                   "token %d \"%s\": more than %d cloud groups, not a METAR",
                                   index, shown, OVC_METAR_MAX_GROUPS);
        g.index = n_groups;
        g.type = group_type(&g);
        g.coverage = amount_coverage[g.amount];
        if (station_elevation_m + g.height_m > METAR_BASE_MAX_M) {
            text_note(&notes, "skipped %s: base %.0f m, above the %.0f m layers may have",
                      g.code, station_elevation_m + g.height_m, METAR_BASE_MAX_M);
            continue;
        }
        groups[n_groups++] = g;
    }

    /* Rank them, then keep what fits: at most OVERCAST_MAX_LAYERS and capacity, none closer
     * than METAR_MIN_SEPARATION_M to one kept; `kept` is sorted by base. */
    int order[OVC_METAR_MAX_GROUPS];
    for (int i = 0; i < n_groups; i++) {
        int j = i;
        for (; j > 0 && ranks_before(&groups[i], &groups[order[j - 1]]); j--)
            order[j] = order[j - 1];
        order[j] = i;
    }
    int limit = capacity < OVERCAST_MAX_LAYERS ? capacity : OVERCAST_MAX_LAYERS;
    const metar_group *kept[OVERCAST_MAX_LAYERS];
    int n = 0;
    for (int r = 0; r < n_groups; r++) {
        const metar_group *g = &groups[order[r]];
        const metar_group *near = NULL;
        for (int k = 0; k < n && !near; k++)
            if (fabs(kept[k]->height_m - g->height_m) < METAR_MIN_SEPARATION_M)
                near = kept[k];
        if (near) {
            text_note(&notes, "dropped %s: within %.0f m of %s", g->code,
                      METAR_MIN_SEPARATION_M, near->code);
        } else if (n == limit) {
            if (limit < OVERCAST_MAX_LAYERS)
                text_note(&notes, "dropped %s: capacity %d", g->code, capacity);
            else
                text_note(&notes, "dropped %s: at most %d layers", g->code, limit);
        } else {
            int j = n++;
            for (; j > 0 && kept[j - 1]->height_m > g->height_m; j--)
                kept[j] = kept[j - 1];
            kept[j] = g;
        }
    }

    /* The layers, each ending METAR_GAP_M below the next one's base. */
    overcast_layer layers[OVERCAST_MAX_LAYERS];
    for (int k = 0; k < n; k++) {
        double base = station_elevation_m + kept[k]->height_m;
        double top_max = k + 1 < n ? station_elevation_m + kept[k + 1]->height_m - METAR_GAP_M
                                   : METAR_TOP_MAX_M;
        double thickness = fmin(group_depth_m(kept[k]), fmin(top_max, METAR_TOP_MAX_M) - base);
        overcast_layer l = {0};
        l.type = kept[k]->type;
        l.coverage = kept[k]->coverage;
        l.base_m = base;
        l.thickness_m = fmax(thickness, METAR_MIN_THICKNESS_M);
        layers[k] = l;
    }
    overcast_message check;
    if (ovc_layers_check(layers, n, &check) != OVERCAST_OK)
        return ovc_message_set(msg, OVERCAST_FORMAT_ERROR,
                               "bug: the layers decoded from the report fail the layer check "
                               "(%s)", check.text);

    if (n > 0)
        memcpy(out, layers, (size_t)n * sizeof layers[0]);
    *count = n;
    if (msg) {
        metar_text summary = {{{0}}, 0};
        if (n_sky == 0)
            text_add(&summary, "no sky condition groups: 0 layers");
        else if (n == 0 && clear && strcmp(clear, "CAVOK") == 0)
            text_add(&summary, "no cloud below 1500 m above the station and no CB or TCU "
                               "(CAVOK): 0 layers");
        else if (n == 0 && clear)
            text_add(&summary, "no cloud (SKC, CLR, NSC or NCD): 0 layers");
        else
            text_add(&summary, "%d layer%s", n, n == 1 ? "" : "s");
        for (int k = 0; k < n; k++)
            text_add(&summary, "%s%s %s", k ? ", " : ": ", kept[k]->code,
                     type_word(kept[k]->type));
        if (notes.len)
            text_add(&summary, "; %s", notes.m.text);
        *msg = summary.m;
    }
    return OVERCAST_OK;
}

overcast_status overcast_layers_from_metar(const char *report, double station_elevation_m,
                                           overcast_layer *out, int capacity, int *count,
                                           overcast_message *msg)
{
    return ovc_metar_layers(report, station_elevation_m, out, capacity, count, msg);
}
