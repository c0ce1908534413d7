/* One benchmark driver for every variant (ours and the peers).
 *
 * Each variant exposes the same three C functions (see variants.h, written
 * per robot by benchmarks/kernels.py):
 *   rnea(q, dq, ddq, tau)  inverse dynamics
 *   crba(q, M)             mass matrix, full, column-major
 *   aba(q, dq, tau, ddq)   forward dynamics
 * and is called through the same kind of function pointer, on the same
 * fixed set of seeded random states.
 *
 *   bench verify            every variant against the reference (the first
 *                           variant, Pinocchio) on all states; exit 1 on a miss
 *   bench time REPEATS      REPEATS rounds; in each round every variant and
 *                           function runs once over all states (interleaved);
 *                           prints one line per (variant, function) with the
 *                           median, min and max ns per call over the rounds
 *   bench count V F         runs function F of variant V once over all states
 *                           inside bench_loop (for callgrind --toggle-collect)
 *
 * Our kernels include friction (the peers have none): for the comparison
 * the variant's `friction` function, when present, is subtracted from its
 * torque and added to the torque given to its forward dynamics.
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

enum { F_RNEA, F_CRBA, F_ABA, NFUNCTIONS };
static const char *const function_names[NFUNCTIONS] = { "rnea", "crba", "aba" };

static double states_q[NSTATES][NQ], states_dq[NSTATES][NQ], states_x[NSTATES][NQ];
static double outputs[NSTATES][NQ * NQ];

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
    return f == F_RNEA ? v->rnea : (f == F_CRBA ? v->crba : v->aba);
}

static int output_size(int f)
{
    return f == F_CRBA ? NQ * NQ : NQ;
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

/* One state through a variant, adjusted to the peers' semantics (no friction). */
static void evaluate(const struct bench_variant *v, int f, int s, double *out)
{
    double friction[NQ], tau[NQ];
    int i;
    if (v->friction && f != F_CRBA) {
        v->friction(states_dq[s], friction);
    }
    if (f == F_ABA && v->friction) {
        for (i = 0; i < NQ; ++i) {
            tau[i] = states_x[s][i] + friction[i];
        }
        v->aba(states_q[s], states_dq[s], tau, out);
        return;
    }
    function_of(v, f)(states_q[s], states_dq[s], states_x[s], out);
    if (f == F_RNEA && v->friction) {
        for (i = 0; i < NQ; ++i) {
            out[i] -= friction[i];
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
            for (s = 0; s < NSTATES; ++s) {
                double a[NQ * NQ], b[NQ * NQ];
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
                   worst <= 1e-10 ? "ok" : "FAIL");
            if (!(worst <= 1e-10)) {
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
    for (v = 0; v < BENCH_NVARIANTS; ++v) {  /* warm-up */
        for (f = 0; f < NFUNCTIONS; ++f) {
            bench_loop(function_of(&bench_variants[v], f));
        }
    }
    for (r = 0; r < repeats; ++r) {
        for (v = 0; v < BENCH_NVARIANTS; ++v) {
            for (f = 0; f < NFUNCTIONS; ++f) {
                double start = now_ns();
                bench_loop(function_of(&bench_variants[v], f));
                samples[v][f][r] = (now_ns() - start) / NSTATES;
            }
        }
    }
    for (v = 0; v < BENCH_NVARIANTS; ++v) {
        for (f = 0; f < NFUNCTIONS; ++f) {
            double *x = samples[v][f];
            qsort(x, (size_t)repeats, sizeof(double), compare_doubles);
            printf("time %s %s %.2f %.2f %.2f\n", bench_variants[v].name, function_names[f],
                   x[repeats / 2], x[0], x[repeats - 1]);
        }
    }
    return 0;
}

static int count(const char *variant, const char *function)
{
    int v, f;
    for (v = 0; v < BENCH_NVARIANTS; ++v) {
        for (f = 0; f < NFUNCTIONS; ++f) {
            if (strcmp(bench_variants[v].name, variant) == 0 && strcmp(function_names[f], function) == 0) {
                bench_loop(function_of(&bench_variants[v], f));
                return 0;
            }
        }
    }
    fprintf(stderr, "bench: no variant %s with function %s\n", variant, function);
    return 2;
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
    if (argc == 2 && strcmp(argv[1], "verify") == 0) {
        return verify();
    }
    if (argc == 3 && strcmp(argv[1], "time") == 0) {
        return time_all(atoi(argv[2]));
    }
    if (argc == 4 && strcmp(argv[1], "count") == 0) {
        return count(argv[2], argv[3]);
    }
    if (argc == 2 && strcmp(argv[1], "list") == 0) {
        for (v = 0; v < BENCH_NVARIANTS; ++v) {
            printf("%s\n", bench_variants[v].name);
        }
        return 0;
    }
    fprintf(stderr, "usage: bench verify | time REPEATS | count VARIANT FUNCTION | list\n");
    return 2;
}
