/* One benchmark driver for every variant (ours and the peers).
 *
 * Each variant exposes up to five C functions of one ABI (see variants.h,
 * written per robot by benchmarks/kernels.py; a missing one is NULL):
 *   rnea(q, dq, ddq, tau)               inverse dynamics
 *   crba(q, M)                          mass matrix, full, column-major
 *   aba(q, dq, tau, ddq)                forward dynamics
 *   rnea_derivatives(q, dq, ddq, out)   n x 2n: [d tau / d q, d tau / d dq]
 *   aba_derivatives(q, dq, tau, out)    n x 3n: [d ddq / d q, d ddq / d dq, M^-1]
 * (outputs column-major) and is called through the same kind of function
 * pointer, on the same fixed set of seeded random states.
 *
 *   bench verify [F...]       every variant against the reference (the first
 *                             variant, Pinocchio) on all states; exit 1 on a miss
 *   bench time REPEATS [F...] REPEATS rounds; in each round every variant and
 *                             function runs once over all states (interleaved);
 *                             prints one line per (variant, function) with the
 *                             median, min and max ns per call over the rounds
 *   bench count V F           runs function F of variant V once over all states
 *                             inside bench_loop (for callgrind --toggle-collect)
 *   bench dump V F            every state's inputs and V's output of F (as
 *                             verify sees it), %.17g, one state a line
 * (F...: the functions to run, default all).
 *
 * Our kernels include friction (the peers have none): for the comparison
 * the variant's `friction` function, when present, is subtracted from its
 * torque and added to the torque given to its forward dynamics. For the
 * derivatives, the friction's own derivative D = d friction / d dq
 * (diagonal: viscous; Coulomb and offset are constant away from dq = 0) is
 * taken exactly from two friction values of one sign, D_j = (f_j(2 dq) -
 * f_j(dq)) / dq_j, and removed: d tau / d dq -= D; and, with
 * the torque shifted by friction(dq), d ddq / d dq += M^-1 D.
 */
#define _POSIX_C_SOURCE 199309L
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "variants.h"

#define NQ BENCH_NQ
#define NSTATES 1000

typedef void (*kernel_fn)(const double *a, const double *b, const double *c, double *out);

enum { F_RNEA, F_CRBA, F_ABA, F_RNEA_D, F_ABA_D, NFUNCTIONS };
static const char *const function_names[NFUNCTIONS] = {
    "rnea", "crba", "aba", "rnea_derivatives", "aba_derivatives"
};
#define MAX_OUT (3 * NQ * NQ)

static double states_q[NSTATES][NQ], states_dq[NSTATES][NQ], states_x[NSTATES][NQ];
static double outputs[NSTATES][MAX_OUT];
static int selected[NFUNCTIONS];

static uint64_t rng_state = 0x2545F4914F6CDD1DULL;

/* splitmix64: a fixed, portable stream (the same states on every machine) */
static double uniform(double lo, double hi)
{
    uint64_t z = (rng_state += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    z ^= z >> 31;
    return lo + (hi - lo) * ((double)(z >> 11) / 9007199254740992.0);
}

static void make_states(void)
{
    int s, i;
    for (s = 0; s < NSTATES; ++s) {
        for (i = 0; i < NQ; ++i) {
            double lo = bench_q_lower[i] > -M_PI_BOUND ? bench_q_lower[i] : -M_PI_BOUND;
            double hi = bench_q_upper[i] < M_PI_BOUND ? bench_q_upper[i] : M_PI_BOUND;
            states_q[s][i] = uniform(lo, hi);
            states_dq[s][i] = uniform(-2.0, 2.0);
            states_x[s][i] = uniform(-5.0, 5.0);
        }
    }
}

static kernel_fn function_of(const struct bench_variant *v, int f)
{
    return v->fn[f];
}

static int output_size(int f)
{
    static const int sizes[NFUNCTIONS] = { NQ, NQ * NQ, NQ, 2 * NQ * NQ, 3 * NQ * NQ };
    return sizes[f];
}

static double tolerance(int f)
{
    return f == F_RNEA_D || f == F_ABA_D ? 1e-9 : 1e-10;
}

static int function_index(const char *name)
{
    int f;
    for (f = 0; f < NFUNCTIONS; ++f) {
        if (strcmp(function_names[f], name) == 0) {
            return f;
        }
    }
    return -1;
}

/* selected[] from argv[first..argc-1] (all when none); 0 on an unknown name */
static int select_functions(int argc, char **argv, int first)
{
    int f, k;
    for (f = 0; f < NFUNCTIONS; ++f) {
        selected[f] = argc <= first;
    }
    for (k = first; k < argc; ++k) {
        f = function_index(argv[k]);
        if (f < 0) {
            fprintf(stderr, "bench: no function %s\n", argv[k]);
            return 0;
        }
        selected[f] = 1;
    }
    return 1;
}

/* The measured loop: one call per state, through a function pointer. */
__attribute__((noinline)) void bench_loop(kernel_fn fn)
{
    int s;
    for (s = 0; s < NSTATES; ++s) {
        fn(states_q[s], states_dq[s], states_x[s], outputs[s]);
    }
}

static double now_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1e9 + (double)ts.tv_nsec;
}

/* d friction / d dq (its diagonal) at dq: exact for viscous + Coulomb + offset, dq_j != 0 */
static void friction_slope(const struct bench_variant *v, const double *dq, double *slope)
{
    double twice[NQ], f1[NQ], f2[NQ];
    int i;
    for (i = 0; i < NQ; ++i) {
        twice[i] = 2.0 * dq[i];
    }
    v->friction(dq, f1);
    v->friction(twice, f2);
    for (i = 0; i < NQ; ++i) {
        slope[i] = (f2[i] - f1[i]) / dq[i];
    }
}

/* One state through a variant, adjusted to the peers' semantics (no friction). */
static void evaluate(const struct bench_variant *v, int f, int s, double *out)
{
    double friction[NQ], tau[NQ], slope[NQ];
    int i, j;
    if (!v->friction || f == F_CRBA) {
        function_of(v, f)(states_q[s], states_dq[s], states_x[s], out);
        return;
    }
    v->friction(states_dq[s], friction);
    friction_slope(v, states_dq[s], slope);
    if (f == F_ABA || f == F_ABA_D) {
        for (i = 0; i < NQ; ++i) {
            tau[i] = states_x[s][i] + friction[i];
        }
        function_of(v, f)(states_q[s], states_dq[s], tau, out);
        if (f == F_ABA_D) {  /* d ddq / d dq += M^-1 D */
            for (j = 0; j < NQ; ++j) {
                for (i = 0; i < NQ; ++i) {
                    out[i + NQ * (NQ + j)] += out[i + NQ * (2 * NQ + j)] * slope[j];
                }
            }
        }
        return;
    }
    function_of(v, f)(states_q[s], states_dq[s], states_x[s], out);
    if (f == F_RNEA) {
        for (i = 0; i < NQ; ++i) {
            out[i] -= friction[i];
        }
    } else if (f == F_RNEA_D) {  /* d tau / d dq -= D */
        for (j = 0; j < NQ; ++j) {
            out[j + NQ * (NQ + j)] -= slope[j];
        }
    }
}

static int verify(void)
{
    const struct bench_variant *ref = &bench_variants[0];
    int v, f, s, i, failed = 0;
    for (v = 1; v < BENCH_NVARIANTS; ++v) {
        for (f = 0; f < NFUNCTIONS; ++f) {
            double worst = 0.0;
            if (!selected[f] || !ref->fn[f] || !bench_variants[v].fn[f]) {
                continue;
            }
            for (s = 0; s < NSTATES; ++s) {
                double a[MAX_OUT], b[MAX_OUT];
                evaluate(ref, f, s, a);
                evaluate(&bench_variants[v], f, s, b);
                for (i = 0; i < output_size(f); ++i) {
                    double scale = fabs(a[i]) > 1.0 ? fabs(a[i]) : 1.0;
                    double err = fabs(a[i] - b[i]) / scale;
                    if (!(err <= worst)) {
                        worst = err;  /* NaN propagates as a miss */
                    }
                }
            }
            printf("verify %s %s %.3e %s\n", bench_variants[v].name, function_names[f], worst,
                   worst <= tolerance(f) ? "ok" : "FAIL");
            if (!(worst <= tolerance(f))) {
                failed = 1;
            }
        }
    }
    return failed;
}

static int compare_doubles(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static int time_all(int repeats)
{
    static double samples[BENCH_NVARIANTS][NFUNCTIONS][1000];
    int r, v, f;
    if (repeats < 1 || repeats > 1000) {
        fprintf(stderr, "bench: repeats must be in 1..1000\n");
        return 2;
    }
#define TIMED(v, f) (selected[f] && bench_variants[v].fn[f])
    for (v = 0; v < BENCH_NVARIANTS; ++v) {  /* warm-up */
        for (f = 0; f < NFUNCTIONS; ++f) {
            if (TIMED(v, f)) {
                bench_loop(function_of(&bench_variants[v], f));
            }
        }
    }
    for (r = 0; r < repeats; ++r) {
        for (v = 0; v < BENCH_NVARIANTS; ++v) {
            for (f = 0; f < NFUNCTIONS; ++f) {
                double start;
                if (!TIMED(v, f)) {
                    continue;
                }
                start = now_ns();
                bench_loop(function_of(&bench_variants[v], f));
                samples[v][f][r] = (now_ns() - start) / NSTATES;
            }
        }
    }
    for (v = 0; v < BENCH_NVARIANTS; ++v) {
        for (f = 0; f < NFUNCTIONS; ++f) {
            double *x = samples[v][f];
            if (!TIMED(v, f)) {
                continue;
            }
            qsort(x, (size_t)repeats, sizeof(double), compare_doubles);
            printf("time %s %s %.2f %.2f %.2f\n", bench_variants[v].name, function_names[f],
                   x[repeats / 2], x[0], x[repeats - 1]);
        }
    }
    return 0;
}

/* The index of variant `name` if it has `function`, else -1 (with a message). */
static int find(const char *name, const char *function, int *f)
{
    int v;
    *f = function_index(function);
    for (v = 0; v < BENCH_NVARIANTS; ++v) {
        if (strcmp(bench_variants[v].name, name) == 0 && *f >= 0 && bench_variants[v].fn[*f]) {
            return v;
        }
    }
    fprintf(stderr, "bench: no variant %s with function %s\n", name, function);
    return -1;
}

static int count(const char *variant, const char *function)
{
    int f, v = find(variant, function, &f);
    if (v < 0) {
        return 2;
    }
    bench_loop(function_of(&bench_variants[v], f));
    return 0;
}

static void print_all(const double *x, int n)
{
    int i;
    for (i = 0; i < n; ++i) {
        printf(" %.17g", x[i]);
    }
}

static int dump(const char *variant, const char *function)
{
    int s, f, v = find(variant, function, &f);
    double out[MAX_OUT];
    if (v < 0) {
        return 2;
    }
    for (s = 0; s < NSTATES; ++s) {
        evaluate(&bench_variants[v], f, s, out);
        printf("state");
        print_all(states_q[s], NQ);
        print_all(states_dq[s], NQ);
        print_all(states_x[s], NQ);
        print_all(out, output_size(f));
        printf("\n");
    }
    return 0;
}

int main(int argc, char **argv)
{
    int v;
    for (v = 0; v < BENCH_NVARIANTS; ++v) {
        if (bench_variants[v].init) {
            bench_variants[v].init();
        }
    }
    make_states();
    if (argc >= 2 && strcmp(argv[1], "verify") == 0) {
        return select_functions(argc, argv, 2) ? verify() : 2;
    }
    if (argc >= 3 && strcmp(argv[1], "time") == 0) {
        return select_functions(argc, argv, 3) ? time_all(atoi(argv[2])) : 2;
    }
    if (argc == 4 && strcmp(argv[1], "count") == 0) {
        return count(argv[2], argv[3]);
    }
    if (argc == 4 && strcmp(argv[1], "dump") == 0) {
        return dump(argv[2], argv[3]);
    }
    if (argc == 2 && strcmp(argv[1], "list") == 0) {
        for (v = 0; v < BENCH_NVARIANTS; ++v) {
            printf("%s\n", bench_variants[v].name);
        }
        return 0;
    }
    fprintf(stderr, "usage: bench verify [F...] | time REPEATS [F...] | count VARIANT F | dump VARIANT F"
            " | list\n");
    return 2;
}
