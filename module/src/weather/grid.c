/*
 * grid.c - weather grids: building them (values copied, missing heights given the role's
 * defaults, types from the rules) and their value at any point; see grid.h.
 */
#include "weather/grid.h"

#include "weather/grib.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Metres per degree of arc on the mean sphere (R = 6371008.8 m). */
#define OVC_M_PER_DEG (6371008.8 * OVC_PI / 180.0)
/* Points of a POINTS grid blended at a query (and one more for the taper). */
#define OVC_GRID_NEAREST 4
/* The most points a query looks at: far above what a real grid's neighbourhood holds (tens),
 * a bound on the time a degenerate grid costs. */
#define OVC_GRID_SCAN_MAX 4096L

static const float role_base_m[] = {800.0f, 3000.0f, 8000.0f, 1000.0f, 1000.0f};
static const float role_top_m[] = {1800.0f, 4500.0f, 9500.0f, 8000.0f, 2200.0f};

overcast_cloud_type ovc_grid_type_rule(ovc_grid_role role, double coverage, double thickness_m,
                                       double convective)
{
    if (!(coverage > 0.0))
        return OVERCAST_CLOUD_NONE;
    switch (role) {
    case OVC_ROLE_LOW:
        if (convective >= 0.5 && coverage < 0.7)
            return OVERCAST_CLOUD_CUMULUS;
        if (coverage >= 0.9 && thickness_m < 600.0)
            return OVERCAST_CLOUD_STRATUS;
        return OVERCAST_CLOUD_STRATOCUMULUS;
    case OVC_ROLE_MIDDLE:
        if (coverage >= 0.8)
            return thickness_m > 3000.0 ? OVERCAST_CLOUD_NIMBOSTRATUS : OVERCAST_CLOUD_ALTOSTRATUS;
        return OVERCAST_CLOUD_ALTOCUMULUS;
    case OVC_ROLE_HIGH:
        return coverage >= 0.7 ? OVERCAST_CLOUD_CIRROSTRATUS : OVERCAST_CLOUD_CIRRUS;
    case OVC_ROLE_CONVECTIVE:
        return convective >= 1.0 ? OVERCAST_CLOUD_CUMULONIMBUS : OVERCAST_CLOUD_CUMULUS;
    case OVC_ROLE_TOTAL:
    default:
        return convective >= 0.5 && coverage < 0.7 ? OVERCAST_CLOUD_CUMULUS
                                                   : OVERCAST_CLOUD_STRATOCUMULUS;
    }
}

void ovc_grid_retain(ovc_grid *g)
{
    if (g)
        g->refs++;
}

static void grid_free(ovc_grid *g)
{
    const overcast_allocator *a = g->alloc;
    for (int k = 0; k < OVC_WEATHER_SLOTS; k++) {
        ovc_free(a, g->coverage[k]);
        ovc_free(a, g->base_m[k]);
        ovc_free(a, g->top_m[k]);
        ovc_free(a, g->type[k]);
    }
    ovc_free(a, g->lat_deg);
    ovc_free(a, g->lon_deg);
    ovc_free(a, g->unit);
    ovc_free(a, g->band_cols);
    ovc_free(a, g->band_first);
    ovc_free(a, g->bucket_start);
    ovc_free(a, g->bucket_points);
    ovc_free(a, g);
}

void ovc_grid_release(ovc_grid *g)
{
    if (g && --g->refs <= 0)
        grid_free(g);
}

/* Allocates the grid and copies the slot values (point order as given: `map[p]` is the
 * input index of stored point p, or NULL for the identity). */
static overcast_status grid_alloc(const overcast_allocator *alloc, long count, int slots,
                                  const ovc_grid_slot_input *in, const float *convective,
                                  const long *map, ovc_grid **out, overcast_message *msg)
{
    ovc_grid *g = ovc_calloc(alloc, 1, sizeof *g);
    if (!g)
        return ovc_message_set(msg, OVERCAST_OUT_OF_MEMORY, "out of memory for the grid");
    g->refs = 1;
    g->alloc = alloc;
    g->count = count;
    g->slots = slots;
    for (int k = 0; k < slots; k++) {
        g->coverage[k] = ovc_calloc(alloc, (size_t)count, sizeof(float));
        g->base_m[k] = ovc_calloc(alloc, (size_t)count, sizeof(float));
        g->top_m[k] = ovc_calloc(alloc, (size_t)count, sizeof(float));
        g->type[k] = ovc_calloc(alloc, (size_t)count, 1);
        if (!g->coverage[k] || !g->base_m[k] || !g->top_m[k] || !g->type[k]) {
            grid_free(g);
            return ovc_message_set(msg, OVERCAST_OUT_OF_MEMORY,
                                   "out of memory for a grid of %ld points", count);
        }
        ovc_grid_role role = in[k].role;
        for (long p = 0; p < count; p++) {
            long q = map ? map[p] : p;
            float c = in[k].coverage[q];
            float b = in[k].base_m ? in[k].base_m[q] : NAN;
            float t = in[k].top_m ? in[k].top_m[q] : NAN;
            if (!isfinite(b))
                b = role_base_m[role];
            if (!isfinite(t))
                t = isfinite(b) && b > role_top_m[role] - 100.0f
                        ? b + (role_top_m[role] - role_base_m[role])
                        : role_top_m[role];
            if (t < b) { /* crossed bottom and top (rounding in a file): keep the layer */
                float x = t;
                t = b;
                b = x;
            }
            if (t < b + 10.0f)
                t = b + 10.0f;
            g->coverage[k][p] = c;
            g->base_m[k][p] = b;
            g->top_m[k][p] = t;
            double cv = convective ? fmin(fmax(convective[q], 0.0f), 1.0f) : 0.0;
            overcast_cloud_type type = in[k].type;
            if (!(c > 0.0f))
                type = OVERCAST_CLOUD_NONE;
            else if (type == OVERCAST_CLOUD_NONE)
                type = ovc_grid_type_rule(role, c, t - b, cv);
            g->type[k][p] = (uint8_t)type;
        }
    }
    for (int k = 0; k < slots; k++)
        for (long p = 0; p < count; p++)
            if (g->coverage[k][p] > 0.0f && g->top_m[k][p] > g->top_max_m)
                g->top_max_m = g->top_m[k][p];
    *out = g;
    return OVERCAST_OK;
}

overcast_status ovc_grid_new_regular(const overcast_allocator *alloc, long ni, long nj,
                                     double lat0_deg, double dlat_deg, double lon0_deg,
                                     double dlon_deg, int slots, const ovc_grid_slot_input *in,
                                     const float *convective, double edge_m, ovc_grid **out,
                                     overcast_message *msg)
{
    long count = ni * nj;
    long *map = NULL;
    if (dlat_deg < 0.0) { /* rows north to south: store them south to north */
        map = ovc_calloc(alloc, (size_t)count, sizeof *map);
        if (!map)
            return ovc_message_set(msg, OVERCAST_OUT_OF_MEMORY, "out of memory for the grid");
        for (long j = 0; j < nj; j++)
            for (long i = 0; i < ni; i++)
                map[j * ni + i] = (nj - 1 - j) * ni + i;
        lat0_deg += (double)(nj - 1) * dlat_deg;
        dlat_deg = -dlat_deg;
    }
    ovc_grid *g = NULL;
    overcast_status s = grid_alloc(alloc, count, slots, in, convective, map, &g, msg);
    ovc_free(alloc, map);
    if (s != OVERCAST_OK)
        return s;
    g->kind = OVC_GRID_REGULAR;
    g->ni = ni;
    g->nj = nj;
    g->lat0_deg = lat0_deg;
    g->dlat_deg = dlat_deg;
    g->lon0_deg = lon0_deg - 360.0 * floor((lon0_deg + 180.0) / 360.0);
    g->dlon_deg = dlon_deg;
    g->wrap = fabs((double)ni * dlon_deg - 360.0) < 1e-6 * 360.0;
    g->edge_m = edge_m;
    *out = g;
    return OVERCAST_OK;
}

/* ---- the search index of a POINTS grid ------------------------------------------------------ */

static void unit_of(double lat_deg, double lon_deg, double u[3])
{
    double la = lat_deg * OVC_DEG, lo = lon_deg * OVC_DEG;
    u[0] = cos(la) * cos(lo);
    u[1] = cos(la) * sin(lo);
    u[2] = sin(la);
}

/* Band of a latitude and column of a longitude in it. */
static int band_of(const ovc_grid *g, double lat_deg)
{
    int b = (int)floor((lat_deg + 90.0) / 180.0 * g->bucket_rows);
    return b < 0 ? 0 : (b >= g->bucket_rows ? g->bucket_rows - 1 : b);
}

static long column_of(const ovc_grid *g, int band, double lon_deg)
{
    double x = (lon_deg + 180.0) / 360.0;
    x -= floor(x);
    long c = (long)floor(x * g->band_cols[band]);
    return c >= g->band_cols[band] ? g->band_cols[band] - 1 : c;
}

static overcast_status build_index(ovc_grid *g, double cell_rad, overcast_message *msg)
{
    const overcast_allocator *a = g->alloc;
    /* The index covers the sphere: no more than about 4 buckets a point, however close the
     * points lie (a corrupt geometry may put them all in one place). */
    cell_rad = fmax(cell_rad, fmax(sqrt(4.0 * OVC_PI / (4.0 * (double)g->count)), 1e-4));
    ovc_free(a, g->band_cols);
    ovc_free(a, g->band_first);
    ovc_free(a, g->bucket_start);
    ovc_free(a, g->bucket_points);
    g->band_cols = NULL;
    g->band_first = NULL;
    g->bucket_start = g->bucket_points = NULL;
    int rows = (int)fmin(fmax(ceil(OVC_PI / cell_rad), 1.0), 4096.0);
    g->bucket_rows = rows;
    g->band_cols = ovc_calloc(a, (size_t)rows, sizeof(int));
    g->band_first = ovc_calloc(a, (size_t)rows + 1, sizeof(long));
    if (!g->band_cols || !g->band_first)
        return ovc_message_set(msg, OVERCAST_OUT_OF_MEMORY, "out of memory for a grid index");
    long buckets = 0;
    for (int b = 0; b < rows; b++) {
        double lat_lo = -90.0 + 180.0 * b / rows, lat_hi = lat_lo + 180.0 / rows;
        double widest = (lat_lo <= 0.0 && lat_hi >= 0.0) ? 0.0 : fmin(fabs(lat_lo), fabs(lat_hi));
        double cols = floor(2.0 * OVC_PI * cos(widest * OVC_DEG) / cell_rad);
        g->band_cols[b] = (int)fmin(fmax(cols, 1.0), 10000.0);
        g->band_first[b] = buckets;
        buckets += g->band_cols[b];
    }
    g->band_first[rows] = buckets;
    g->buckets = buckets;
    g->bucket_start = ovc_calloc(a, (size_t)buckets + 1, sizeof(long));
    g->bucket_points = ovc_calloc(a, (size_t)g->count, sizeof(long));
    if (!g->bucket_start || !g->bucket_points)
        return ovc_message_set(msg, OVERCAST_OUT_OF_MEMORY, "out of memory for a grid index");
    for (long p = 0; p < g->count; p++) {
        int b = band_of(g, g->lat_deg[p]);
        g->bucket_start[g->band_first[b] + column_of(g, b, g->lon_deg[p]) + 1]++;
    }
    for (long k = 0; k < buckets; k++)
        g->bucket_start[k + 1] += g->bucket_start[k];
    /* Fill with a moving cursor per bucket (bucket_start[k] advanced, then restored). */
    for (long p = 0; p < g->count; p++) {
        int b = band_of(g, g->lat_deg[p]);
        long k = g->band_first[b] + column_of(g, b, g->lon_deg[p]);
        g->bucket_points[g->bucket_start[k]++] = p;
    }
    for (long k = buckets; k > 0; k--)
        g->bucket_start[k] = g->bucket_start[k - 1];
    g->bucket_start[0] = 0;
    return OVERCAST_OK;
}

typedef struct nearest {
    int n;
    long index[OVC_GRID_NEAREST + 1];
    double d2[OVC_GRID_NEAREST + 1]; /* squared chords, ascending */
} nearest;

static void nearest_add(nearest *r, long p, double d2)
{
    int n = r->n;
    if (n == OVC_GRID_NEAREST + 1) {
        if (d2 >= r->d2[n - 1])
            return;
        n--;
    }
    int j = n;
    while (j > 0 && r->d2[j - 1] > d2) {
        r->d2[j] = r->d2[j - 1];
        r->index[j] = r->index[j - 1];
        j--;
    }
    r->d2[j] = d2;
    r->index[j] = p;
    r->n = n + 1;
}

/* The nearest points to (lat, lon) within `radius` (rad of arc). */
static void find_nearest(const ovc_grid *g, double lat_deg, double lon_deg, double radius,
                         nearest *r)
{
    double u[3];
    unit_of(lat_deg, lon_deg, u);
    r->n = 0;
    long examined = 0;
    double rdeg = radius / OVC_DEG;
    int b0 = band_of(g, fmax(lat_deg - rdeg, -90.0)), b1 = band_of(g, fmin(lat_deg + rdeg, 90.0));
    for (int b = b0; b <= b1; b++) {
        double lat_lo = -90.0 + 180.0 * b / g->bucket_rows;
        double lat_hi = lat_lo + 180.0 / g->bucket_rows;
        double polemost = fmax(fabs(lat_lo), fabs(lat_hi));
        long cols = g->band_cols[b];
        double c = cos(fmin(polemost, 90.0) * OVC_DEG);
        long span = cols; /* every column near a pole */
        if (c > 1e-6) {
            double half = rdeg / c; /* degrees of longitude */
            if (half < 180.0)
                span = (long)ceil(half / 360.0 * (double)cols) * 2 + 1;
        }
        long first, last;
        if (span >= cols) {
            first = 0;
            last = cols - 1;
        } else {
            long mid = column_of(g, b, lon_deg);
            first = mid - span / 2;
            last = mid + span / 2;
        }
        for (long cc = first; cc <= last; cc++) {
            long col = ((cc % cols) + cols) % cols;
            long k = g->band_first[b] + col;
            for (long e = g->bucket_start[k]; e < g->bucket_start[k + 1]; e++) {
                if (++examined > OVC_GRID_SCAN_MAX)
                    break; /* a degenerate grid (thousands of points in one place) */
                long p = g->bucket_points[e];
                const float *v = &g->unit[3 * p];
                double dx = v[0] - u[0], dy = v[1] - u[1], dz = v[2] - u[2];
                nearest_add(r, p, dx * dx + dy * dy + dz * dz);
            }
            if (span >= cols && cc == last)
                break;
        }
    }
    /* Only points within the radius count. */
    double chord = 2.0 * sin(0.5 * fmin(radius, OVC_PI));
    while (r->n > 0 && r->d2[r->n - 1] > chord * chord)
        r->n--;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

overcast_status ovc_grid_new_points(const overcast_allocator *alloc, long count,
                                    const double *lat_deg, const double *lon_deg, int slots,
                                    const ovc_grid_slot_input *in, const float *convective,
                                    double edge_m, ovc_grid **out, overcast_message *msg)
{
    ovc_grid *g = NULL;
    overcast_status s = grid_alloc(alloc, count, slots, in, convective, NULL, &g, msg);
    if (s != OVERCAST_OK)
        return s;
    g->kind = OVC_GRID_POINTS;
    g->edge_m = edge_m;
    g->lat_deg = ovc_calloc(alloc, (size_t)count, sizeof(float));
    g->lon_deg = ovc_calloc(alloc, (size_t)count, sizeof(float));
    g->unit = ovc_calloc(alloc, (size_t)count * 3, sizeof(float));
    if (!g->lat_deg || !g->lon_deg || !g->unit) {
        grid_free(g);
        return ovc_message_set(msg, OVERCAST_OUT_OF_MEMORY, "out of memory for %ld points",
                               count);
    }
    double lat_min = 90.0, lat_max = -90.0;
    for (long p = 0; p < count; p++) {
        double u[3];
        double lon = lon_deg[p] - 360.0 * floor((lon_deg[p] + 180.0) / 360.0);
        g->lat_deg[p] = (float)lat_deg[p];
        g->lon_deg[p] = (float)lon;
        unit_of(lat_deg[p], lon, u);
        for (int c = 0; c < 3; c++)
            g->unit[3 * p + c] = (float)u[c];
        lat_min = fmin(lat_min, lat_deg[p]);
        lat_max = fmax(lat_max, lat_deg[p]);
    }
    /* A first cell size from the area the points span, then the median distance to the
     * nearest point over up to 512 of them, and the index rebuilt at that size. */
    double band_area = 2.0 * OVC_PI * (sin(lat_max * OVC_DEG) - sin(lat_min * OVC_DEG));
    double cell = sqrt(fmax(band_area, 1e-8) / (double)count);
    s = build_index(g, cell, msg);
    double d[512];
    int nd = 0;
    long stride = count > 512 ? count / 512 : 1;
    for (long p = 0; p < count && nd < 512; p += stride) {
        nearest r;
        find_nearest(g, g->lat_deg[p], g->lon_deg[p], 4.0 * cell, &r);
        if (r.n >= 2)
            d[nd++] = 2.0 * asin(fmin(1.0, 0.5 * sqrt(r.d2[1])));
    }
    if (s == OVERCAST_OK && nd > 0) {
        qsort(d, (size_t)nd, sizeof d[0], cmp_double);
        g->spacing_rad = d[nd / 2];
        s = build_index(g, fmax(g->spacing_rad, 1e-6), msg);
    } else {
        g->spacing_rad = cell;
    }
    if (s != OVERCAST_OK) {
        grid_free(g);
        return s;
    }
    *out = g;
    return OVERCAST_OK;
}

/* ---- sampling ------------------------------------------------------------------------------ */

/* Blends the present points (weights w, summing to 1 over all n) of slot k into v; returns
 * the share of the weight that was present. */
static double blend_points(const ovc_grid *g, int k, int n, const long *idx, const double *w,
                           ovc_slot_value *v)
{
    double present = 0.0, cov = 0.0, hw = 0.0, base = 0.0, top = 0.0, best = -1.0;
    int type = OVERCAST_CLOUD_NONE;
    double bw = 0.0, bbase = 0.0, btop = 0.0; /* heights of the clear points, by weight */
    for (int i = 0; i < n; i++) {
        long p = idx[i];
        float c = g->coverage[k][p];
        if (!(c == c) || !(w[i] > 0.0))
            continue;
        present += w[i];
        cov += w[i] * c;
        double ch = w[i] * c;
        if (ch > 0.0) {
            hw += ch;
            base += ch * g->base_m[k][p];
            top += ch * g->top_m[k][p];
        }
        bw += w[i];
        bbase += w[i] * g->base_m[k][p];
        btop += w[i] * g->top_m[k][p];
        if (g->type[k][p] != OVERCAST_CLOUD_NONE && w[i] * (c + 1e-6) > best) {
            best = w[i] * (c + 1e-6);
            type = g->type[k][p];
        }
    }
    if (!(present > 0.0))
        return 0.0;
    v->coverage = (float)fmin(fmax(cov / present, 0.0), 1.0);
    if (hw > 0.0) {
        v->base_m = (float)(base / hw);
        v->top_m = (float)(top / hw);
    } else {
        v->base_m = (float)(bbase / bw);
        v->top_m = (float)(btop / bw);
    }
    v->type = v->coverage > 0.0f ? (overcast_cloud_type)type : OVERCAST_CLOUD_NONE;
    return present;
}

/* 1 inside, falling smoothly to 0 at `edge_m` outside. */
static double edge_weight(double outside_m, double edge_m)
{
    if (!(outside_m > 0.0))
        return 1.0;
    if (outside_m >= edge_m)
        return 0.0;
    double x = 1.0 - outside_m / edge_m;
    return x * x * (3.0 - 2.0 * x);
}

static void sample_regular(const ovc_grid *g, double lat_deg, double lon_deg,
                           ovc_weather_column *out, double weight[OVC_WEATHER_SLOTS])
{
    double y = (lat_deg - g->lat0_deg) / g->dlat_deg, out_lat = 0.0;
    double ymax = (double)(g->nj - 1);
    if (y < 0.0) {
        out_lat = -y * g->dlat_deg;
        y = 0.0;
    } else if (y > ymax) {
        out_lat = (y - ymax) * g->dlat_deg;
        y = ymax;
    }
    double east = lon_deg - g->lon0_deg;
    east -= 360.0 * floor(east / 360.0); /* [0, 360) */
    double x = east / g->dlon_deg, out_lon = 0.0;
    double xmax = g->wrap ? (double)g->ni : (double)(g->ni - 1);
    if (x >= xmax && !g->wrap) {
        double past_east = (x - xmax) * g->dlon_deg, before_west = 360.0 - east;
        if (past_east <= before_west) {
            out_lon = past_east;
            x = xmax;
        } else {
            out_lon = before_west;
            x = 0.0;
        }
    } else if (x >= xmax) {
        x -= xmax;
    }
    long j0 = (long)floor(y), i0 = (long)floor(x);
    if (j0 >= g->nj - 1)
        j0 = g->nj - 2;
    if (j0 < 0)
        j0 = 0;
    if (!g->wrap && i0 >= g->ni - 1)
        i0 = g->ni - 2;
    if (i0 < 0)
        i0 = 0;
    double fy = y - (double)j0, fx = x - (double)i0;
    long i1 = g->wrap ? (i0 + 1) % g->ni : i0 + 1;
    long idx[4] = {j0 * g->ni + i0, j0 * g->ni + i1, (j0 + 1) * g->ni + i0,
                   (j0 + 1) * g->ni + i1};
    double w[4] = {(1 - fx) * (1 - fy), fx * (1 - fy), (1 - fx) * fy, fx * fy};
    double lat_c = fmin(fabs(lat_deg), 90.0) * OVC_DEG;
    double outside = OVC_M_PER_DEG * sqrt(out_lat * out_lat +
                                          (out_lon * cos(lat_c)) * (out_lon * cos(lat_c)));
    double ew = edge_weight(outside, g->edge_m);
    for (int k = 0; k < g->slots; k++)
        weight[k] = ew > 0.0 ? ew * blend_points(g, k, 4, idx, w, &out->slot[k]) : 0.0;
}

static void sample_points(const ovc_grid *g, double lat_deg, double lon_deg,
                          ovc_weather_column *out, double weight[OVC_WEATHER_SLOTS])
{
    double reach = 1.5 * g->spacing_rad;
    double radius = reach + g->edge_m / (OVC_M_PER_DEG / OVC_DEG);
    nearest r;
    find_nearest(g, lat_deg, lon_deg, fmax(radius, 2.5 * g->spacing_rad), &r);
    if (r.n == 0)
        return;
    double d1 = 2.0 * asin(fmin(1.0, 0.5 * sqrt(r.d2[0])));
    double ew = edge_weight((d1 - reach) * (OVC_M_PER_DEG / OVC_DEG), g->edge_m);
    if (!(ew > 0.0))
        return;
    double w[OVC_GRID_NEAREST];
    int n = r.n > OVC_GRID_NEAREST ? OVC_GRID_NEAREST : r.n;
    /* Inverse squared distance, tapered to 0 at the distance of the next point so that the
     * set of neighbours can change without a jump; exact at a point itself. */
    double cut = r.n > OVC_GRID_NEAREST ? 1.0 / fmax(r.d2[OVC_GRID_NEAREST], 1e-30) : 0.0;
    double sum = 0.0;
    if (r.d2[0] < 1e-18) {
        n = 1;
        w[0] = 1.0;
        sum = 1.0;
    } else {
        for (int i = 0; i < n; i++) {
            w[i] = fmax(1.0 / r.d2[i] - cut, 0.0);
            sum += w[i];
        }
    }
    if (!(sum > 0.0))
        return;
    for (int i = 0; i < n; i++)
        w[i] /= sum;
    for (int k = 0; k < g->slots; k++)
        weight[k] = ew * blend_points(g, k, n, r.index, w, &out->slot[k]);
}

void ovc_grid_sample(const ovc_grid *g, double lat_deg, double lon_deg, ovc_weather_column *out,
                     double weight[OVC_WEATHER_SLOTS])
{
    memset(out, 0, sizeof *out);
    for (int k = 0; k < OVC_WEATHER_SLOTS; k++)
        weight[k] = 0.0;
    if (g->kind == OVC_GRID_REGULAR)
        sample_regular(g, lat_deg, lon_deg, out, weight);
    else
        sample_points(g, lat_deg, lon_deg, out, weight);
}

double ovc_grid_top_m(const ovc_grid *g)
{
    return g->top_max_m;
}

/* ---- host grids ---------------------------------------------------------------------------- */

/* Checks and converts one array of a host grid layer into metres or a fraction. */
static overcast_status host_values(const float *in, long count, int layer, const char *field,
                                   double lo, double hi, double scale, bool pascals,
                                   float *out, overcast_message *msg)
{
    for (long p = 0; p < count; p++) {
        float v = in[p];
        if (v != v) {
            out[p] = NAN;
            continue;
        }
        /* Coverage packed a little past its range (GRIB's packing, rounding) is clamped. */
        double slack = pascals ? 0.0 : 1e-3 * (hi - lo);
        if (!(v >= lo - slack && v <= hi + slack))
            return ovc_message_set(msg, OVERCAST_INVALID_ARGUMENT,
                                   "grid.layers[%d].%s[%ld] = %g: must be %g..%g%s", layer, field,
                                   p, (double)v, lo, hi,
                                   scale == 0.01 ? " (%)" : (pascals ? " (Pa)" : ""));
        double x = fmin(fmax((double)v, lo), hi);
        out[p] = (float)(pascals ? ovc_pressure_height_m(x) : x * scale);
    }
    return OVERCAST_OK;
}

overcast_status ovc_grid_from_host(const overcast_allocator *alloc, const overcast_weather_grid *g,
                                   ovc_grid **out, overcast_message *msg)
{
    if (g->ni < 2 || g->ni > 65536 || g->nj < 2 || g->nj > 65536)
        return ovc_message_set(msg, OVERCAST_INVALID_ARGUMENT,
                               "grid.ni x nj = %d x %d: each must be 2..65536", g->ni, g->nj);
    long count = (long)g->ni * g->nj;
    if (count > (1L << 26))
        return ovc_message_set(msg, OVERCAST_INVALID_ARGUMENT,
                               "grid.ni x nj = %d x %d: more than 2^26 points", g->ni, g->nj);
#define GRID_RANGE(field, a, b)                                                               \
    if (!(g->field >= (a) && g->field <= (b)))                                                \
        return ovc_message_set(msg, OVERCAST_INVALID_ARGUMENT,                                \
                               "grid." #field " = %g: must be %g..%g", (double)g->field,      \
                               (double)(a), (double)(b));
    GRID_RANGE(lat_first_deg, -90.0, 90.0)
    GRID_RANGE(lat_last_deg, -90.0, 90.0)
    GRID_RANGE(lon_first_deg, -720.0, 720.0)
    GRID_RANGE(lon_last_deg, -720.0, 720.0)
    GRID_RANGE(edge_m, 0.0, 2e7)
    GRID_RANGE(layer_count, 1, OVERCAST_MAX_LAYERS)
#undef GRID_RANGE
    if (g->lat_first_deg == g->lat_last_deg)
        return ovc_message_set(msg, OVERCAST_INVALID_ARGUMENT,
                               "grid.lat_first_deg = lat_last_deg = %g: the rows need a span",
                               g->lat_first_deg);
    if ((int)g->coverage_unit != OVERCAST_COVERAGE_FRACTION &&
        (int)g->coverage_unit != OVERCAST_COVERAGE_PERCENT)
        return ovc_message_set(msg, OVERCAST_INVALID_ARGUMENT,
                               "grid.coverage_unit = %d: not an overcast_coverage_unit",
                               (int)g->coverage_unit);
    if ((int)g->height_unit != OVERCAST_HEIGHT_METRES &&
        (int)g->height_unit != OVERCAST_HEIGHT_PASCALS)
        return ovc_message_set(msg, OVERCAST_INVALID_ARGUMENT,
                               "grid.height_unit = %d: not an overcast_height_unit",
                               (int)g->height_unit);
    double span = g->lon_last_deg - g->lon_first_deg;
    if (span <= 0.0)
        span += 360.0; /* eastward across the antimeridian */
    if (!(span > 0.0 && span <= 360.0))
        return ovc_message_set(msg, OVERCAST_INVALID_ARGUMENT,
                               "grid.lon_first_deg = %g, lon_last_deg = %g: the columns span "
                               "%g deg eastward; must be 0..360", g->lon_first_deg,
                               g->lon_last_deg, span);
    for (int k = 0; k < g->layer_count; k++) {
        const overcast_grid_layer *l = &g->layers[k];
        if (!l->coverage)
            return ovc_message_set(msg, OVERCAST_INVALID_ARGUMENT,
                                   "grid.layers[%d].coverage is NULL", k);
        if ((int)l->role < OVERCAST_GRID_LOW || (int)l->role > OVERCAST_GRID_TOTAL)
            return ovc_message_set(msg, OVERCAST_INVALID_ARGUMENT,
                                   "grid.layers[%d].role = %d: not an overcast_grid_role", k,
                                   (int)l->role);
        if ((int)l->type < OVERCAST_CLOUD_NONE || (int)l->type > OVERCAST_CLOUD_STRATUS)
            return ovc_message_set(msg, OVERCAST_INVALID_ARGUMENT,
                                   "grid.layers[%d].type = %d: not an overcast_cloud_type", k,
                                   (int)l->type);
    }
    if (g->convective)
        for (long p = 0; p < count; p++)
            if (!(g->convective[p] >= 0.0f && g->convective[p] <= 1.0f) &&
                g->convective[p] == g->convective[p])
                return ovc_message_set(msg, OVERCAST_INVALID_ARGUMENT,
                                       "grid.convective[%ld] = %g: must be 0..1", p,
                                       (double)g->convective[p]);

    /* Converted copies: coverage to fractions, heights to metres. */
    float *buf = ovc_calloc(alloc, (size_t)count * 3 * (size_t)g->layer_count, sizeof(float));
    if (!buf)
        return ovc_message_set(msg, OVERCAST_OUT_OF_MEMORY,
                               "out of memory for a %d x %d grid", g->ni, g->nj);
    ovc_grid_slot_input in[OVC_WEATHER_SLOTS];
    memset(in, 0, sizeof in);
    bool pa = g->height_unit == OVERCAST_HEIGHT_PASCALS;
    double hlo = pa ? 1000.0 : -500.0, hhi = pa ? 110000.0 : 25000.0;
    overcast_status s = OVERCAST_OK;
    for (int k = 0; k < g->layer_count && s == OVERCAST_OK; k++) {
        const overcast_grid_layer *l = &g->layers[k];
        float *cov = buf + (size_t)count * 3 * (size_t)k, *base = cov + count, *top = base + count;
        bool pct = g->coverage_unit == OVERCAST_COVERAGE_PERCENT;
        s = host_values(l->coverage, count, k, "coverage", 0.0, pct ? 100.0 : 1.0,
                        pct ? 0.01 : 1.0, false, cov, msg);
        if (s == OVERCAST_OK && l->base)
            s = host_values(l->base, count, k, "base", hlo, hhi, 1.0, pa, base, msg);
        if (s == OVERCAST_OK && l->top)
            s = host_values(l->top, count, k, "top", hlo, hhi, 1.0, pa, top, msg);
        for (long p = 0; s == OVERCAST_OK && l->base && l->top && p < count; p++)
            if (base[p] == base[p] && top[p] == top[p] && !(top[p] > base[p]))
                s = ovc_message_set(msg, OVERCAST_INVALID_ARGUMENT,
                                    "grid.layers[%d]: point %ld has its top (%g m) not above "
                                    "its base (%g m)", k, p, (double)top[p], (double)base[p]);
        in[k].coverage = cov;
        in[k].base_m = l->base ? base : NULL;
        in[k].top_m = l->top ? top : NULL;
        in[k].type = l->type;
        in[k].role = (ovc_grid_role)l->role;
    }
    if (s == OVERCAST_OK) {
        double dlat = (g->lat_last_deg - g->lat_first_deg) / (g->nj - 1);
        double dlon = span / (g->ni - 1);
        /* A grid whose next column after the last would be the first wraps. */
        if (fabs(span + dlon - 360.0) < 1e-6 * 360.0)
            dlon = 360.0 / g->ni;
        s = ovc_grid_new_regular(alloc, g->ni, g->nj, g->lat_first_deg, dlat, g->lon_first_deg,
                                 dlon, g->layer_count, in, g->convective,
                                 g->edge_m > 0.0 ? g->edge_m : 100000.0, out, msg);
        if (s == OVERCAST_OK)
            snprintf((*out)->description, sizeof (*out)->description,
                     "host grid %d x %d, latitudes %g..%g, longitudes %g..%g, %d layer%s",
                     g->ni, g->nj, g->lat_first_deg, g->lat_last_deg, g->lon_first_deg,
                     g->lon_last_deg, g->layer_count, g->layer_count == 1 ? "" : "s");
    }
    ovc_free(alloc, buf);
    return s;
}
