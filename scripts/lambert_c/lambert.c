/*
 * Lambert's point-to-polygon formula in plain C: the cost baseline of radcol's degree-0
 * assembly (docs/performance.md). It meshes the paper's model 1 itself, exactly as radcol
 * does (two 200 x 100 and 200 x 224 rectangles meeting along the x axis, k x k cells, two
 * triangles per cell, S1 "main" diagonals, S2 "checker0"), and fills the n x n matrix
 *
 *     I_ij = -1/2 sum_e atan2(|c_e|, R_e . R_{e+1}) <n_i, c_e> / |c_e|,  c_e = R_e x R_{e+1},
 *     R_e = v_e - t_i  (vertices counter-clockwise about the element's normal),
 *
 * for every node (centroid) i and element j on the other surface (same-surface entries are 0),
 * one thread. No pair of model 1 is clipped by the node's tangent plane (every vertex lies in
 * front or on it), so the test below only guards that.
 *
 * Usage: lambert N [REPEAT]   (N = 4k^2). Prints one JSON line:
 *   {"method":"lambert-c","n":N,"pairs":P,"ns_per_pair":wall,"ns_per_pair_cpu":thread CPU,
 *    "sum":sum of the matrix}
 * times are the best of REPEAT runs.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

typedef struct { double v[3][3]; double n[3]; double c[3]; int surface; } Elem;

static void sub(const double *a, const double *b, double *o) { for (int i = 0; i < 3; i++) o[i] = a[i] - b[i]; }
static double dot(const double *a, const double *b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
static void cross(const double *a, const double *b, double *o) {
    o[0] = a[1] * b[2] - a[2] * b[1];
    o[1] = a[2] * b[0] - a[0] * b[2];
    o[2] = a[0] * b[1] - a[1] * b[0];
}

static int mesh_model1(int k, Elem *out) {
    const double s5 = sqrt(5.0);
    const double eu[2][3] = {{200, 0, 0}, {200, 0, 0}};
    const double ev[2][3] = {{0, 100, 0}, {0, 200, 100}};
    const double nr[2][3] = {{0, 0, 1}, {0, 1 / s5, -2 / s5}};
    int m = 0;
    for (int r = 0; r < 2; r++)
        for (int j = 0; j < k; j++)
            for (int i = 0; i < k; i++) {
                double p[4][3];
                int ij[4][2] = {{i, j}, {i + 1, j}, {i + 1, j + 1}, {i, j + 1}};
                for (int q = 0; q < 4; q++)
                    for (int d = 0; d < 3; d++)
                        p[q][d] = eu[r][d] * ((double)ij[q][0] / k) + ev[r][d] * ((double)ij[q][1] / k);
                /* S1 main; S2 checker0 (main where i + j is even) */
                int main_diag = r == 0 ? 1 : ((i + j) % 2 == 0);
                int tri[2][3];
                if (main_diag) { int t[2][3] = {{0, 1, 2}, {0, 2, 3}}; memcpy(tri, t, sizeof t); }
                else { int t[2][3] = {{0, 1, 3}, {1, 2, 3}}; memcpy(tri, t, sizeof t); }
                for (int t = 0; t < 2; t++) {
                    Elem *e = &out[m++];
                    for (int q = 0; q < 3; q++) memcpy(e->v[q], p[tri[t][q]], sizeof e->v[q]);
                    double a[3], b[3], av[3];
                    sub(e->v[1], e->v[0], a);
                    sub(e->v[2], e->v[0], b);
                    cross(a, b, av);
                    if (dot(av, nr[r]) < 0) { double s[3]; memcpy(s, e->v[1], sizeof s); memcpy(e->v[1], e->v[2], sizeof s); memcpy(e->v[2], s, sizeof s); }
                    memcpy(e->n, nr[r], sizeof e->n);
                    for (int d = 0; d < 3; d++) e->c[d] = (e->v[0][d] + e->v[1][d] + e->v[2][d]) / 3.0;
                    e->surface = r;
                }
            }
    return m;
}

static double lambert(const double *p, const double *np, const Elem *e) {
    double r[3][3];
    for (int q = 0; q < 3; q++) sub(e->v[q], p, r[q]);
    if (dot(r[0], np) < 0 || dot(r[1], np) < 0 || dot(r[2], np) < 0) return NAN; /* not in model 1 */
    double s = 0;
    for (int q = 0; q < 3; q++) {
        const double *a = r[q], *b = r[(q + 1) % 3];
        double c[3];
        cross(a, b, c);
        double cn = sqrt(dot(c, c));
        if (cn > 0) s += atan2(cn, dot(a, b)) * dot(np, c) / cn;
    }
    return -0.5 * s;
}

static double now(clockid_t id) {
    struct timespec t;
    clock_gettime(id, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}

int main(int argc, char **argv) {
    int n = argc > 1 ? atoi(argv[1]) : 1024;
    int repeat = argc > 2 ? atoi(argv[2]) : 3;
    int k = (int)lround(sqrt(n / 4.0));
    if (k < 1 || 4 * k * k != n) { fprintf(stderr, "lambert: N must be 4k^2, got %d\n", n); return 2; }
    Elem *el = malloc(sizeof(Elem) * n);
    double *a = malloc(sizeof(double) * (size_t)n * n);
    if (!el || !a) { fprintf(stderr, "lambert: out of memory\n"); return 1; }
    mesh_model1(k, el);
    long pairs = 0;
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) pairs += el[i].surface != el[j].surface;
    double best_wall = INFINITY, best_cpu = INFINITY, sum = 0;
    for (int rep = 0; rep < repeat; rep++) {
        memset(a, 0, sizeof(double) * (size_t)n * n);
        double w0 = now(CLOCK_MONOTONIC), c0 = now(CLOCK_THREAD_CPUTIME_ID);
        for (int i = 0; i < n; i++)
            for (int j = 0; j < n; j++)
                if (el[i].surface != el[j].surface) a[(size_t)i * n + j] = lambert(el[i].c, el[i].n, &el[j]);
        double w = now(CLOCK_MONOTONIC) - w0, c = now(CLOCK_THREAD_CPUTIME_ID) - c0;
        if (w < best_wall) best_wall = w;
        if (c < best_cpu) best_cpu = c;
    }
    for (size_t q = 0; q < (size_t)n * n; q++) sum += a[q];
    printf("{\"method\":\"lambert-c\",\"n\":%d,\"pairs\":%ld,\"repeat\":%d,\"ns_per_pair\":%.2f,\"ns_per_pair_cpu\":%.2f,\"sum\":%.17g}\n",
           n, pairs, repeat, best_wall * 1e9 / pairs, best_cpu * 1e9 / pairs, sum);
    free(a);
    free(el);
    return 0;
}
