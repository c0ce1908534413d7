/* csv_log.h: the harness's log, buffered as doubles and written as CSV.
 *
 * The loop appends each row's doubles to a buffer in static storage
 * (csv_log_row); the text is made only when the buffer is full and at the
 * end (csv_log_flush, csv_log_close). Every column has its printf format,
 * "%.9g", "%.12g" or "%d" (a whole number held as a double), and the text is
 * byte for byte what fprintf with that format writes: csv_format_g prints
 * "%.<digits>g" itself when the decimal rounding is certain and asks
 * snprintf otherwise (a value within the scaling error of a rounding tie,
 * a value out of the exact powers of ten, a NaN or an infinity).
 *
 * A binary log (csv_log_open's binary = 1) keeps the header line as text and
 * writes each row as its doubles in the machine's byte order, unrounded: the
 * Python API reads it with numpy.frombuffer, with no text in between.
 *
 * Hand-written, included by harness.c only; C99, no allocation. Built with
 * -DCSV_LOG_PRINTF every value goes through snprintf (the tests' reference).
 */
#ifndef ROBOGEN_CSV_LOG_H
#define ROBOGEN_CSV_LOG_H

#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#define CSV_MAX_COLUMNS 128
/* doubles held before the text is written: 4 MB, a whole default log of most scenarios */
#define CSV_BUFFER_VALUES (1 << 19)
/* the column formats */
#define CSV_G9 9
#define CSV_G12 12
#define CSV_INT 0

typedef struct {
    FILE *file;
    int columns;
    int binary;                            /* 1: rows as raw doubles after the header line */
    unsigned char digits[CSV_MAX_COLUMNS]; /* CSV_G9, CSV_G12 or CSV_INT per column */
    long used;                             /* doubles in the buffer */
    double values[CSV_BUFFER_VALUES];
} csv_log;

/* The powers of ten a double holds exactly (10^22 is the last). */
static const double csv_pow10[23] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                     1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

/* |x| 10^k rounded once to long double (|k| <= 22: the power is exact) */
static long double csv_scale(double a, int k)
{
    return k >= 0 ? (long double)a * (long double)csv_pow10[k] : (long double)a / (long double)csv_pow10[-k];
}

/* x printed as printf's "%.<digits>g" (1 <= digits <= 17) into out (at least 32 chars);
 * returns the number of characters, without the terminating zero. */
static int csv_format_g(char *out, double x, int digits)
{
    char d[20];
    const double a = fabs(x);
    const long double low = (long double)csv_pow10[digits - 1], high = (long double)csv_pow10[digits];
    long double y, frac;
    uint64_t n;
    int e10, k, i, len = 0, last, tries;
#ifdef CSV_LOG_PRINTF /* the reference of the tests: every value by snprintf */
    if (a >= 0.0) {
        return snprintf(out, 32, "%.*g", digits, x);
    }
#endif
    if (!(a > 0.0) || a > 1e300 || a < 1e-300 || digits > 17 || digits < 1) {
        if (a == 0.0) {
            if (signbit(x)) {
                out[len++] = '-';
            }
            out[len++] = '0';
            out[len] = '\0';
            return len;
        }
        return snprintf(out, 32, "%.*g", digits, x);
    }
    /* the decimal exponent: log10(2) (e2 - 1) is within one of it */
    (void)frexp(a, &e10);
    e10 = (int)floor((e10 - 1) * 0.30102999566398120);
    for (tries = 0;; ++tries) {
        k = digits - 1 - e10;
        if (k > 22 || k < -22 || tries > 2) {
            return snprintf(out, 32, "%.*g", digits, x);
        }
        y = csv_scale(a, k);
        if (y < low) {
            --e10;
        } else if (y >= high) {
            ++e10;
        } else {
            break;
        }
    }
    n = (uint64_t)y;
    frac = y - (long double)n;
    /* y is |x| 10^k within half an ulp: near a tie the rounding is printf's to decide */
    if (fabsl(frac - 0.5L) <= 4.0L * LDBL_EPSILON * y + 1e-30L) {
        return snprintf(out, 32, "%.*g", digits, x);
    }
    if (frac > 0.5L) {
        ++n;
        if ((long double)n >= high) { /* 99..9.6 -> 10..0 */
            n /= 10;
            ++e10;
        }
    }
    for (i = digits - 1; i >= 0; --i) {
        d[i] = (char)('0' + (int)(n % 10));
        n /= 10;
    }
    for (last = digits - 1; last > 0 && d[last] == '0'; --last) {
    }
    if (signbit(x)) {
        out[len++] = '-';
    }
    if (e10 < -4 || e10 >= digits) { /* d.ddde+XX */
        int e = e10 < 0 ? -e10 : e10;
        out[len++] = d[0];
        if (last > 0) {
            out[len++] = '.';
            memcpy(out + len, d + 1, (size_t)last);
            len += last;
        }
        out[len++] = 'e';
        out[len++] = e10 < 0 ? '-' : '+';
        if (e >= 100) {
            out[len++] = (char)('0' + e / 100);
        }
        out[len++] = (char)('0' + e / 10 % 10);
        out[len++] = (char)('0' + e % 10);
    } else if (e10 >= 0) { /* ddd.ddd */
        memcpy(out + len, d, (size_t)e10 + 1);
        len += e10 + 1;
        if (last > e10) {
            out[len++] = '.';
            memcpy(out + len, d + e10 + 1, (size_t)(last - e10));
            len += last - e10;
        }
    } else { /* 0.000ddd */
        out[len++] = '0';
        out[len++] = '.';
        for (i = 0; i < -e10 - 1; ++i) {
            out[len++] = '0';
        }
        memcpy(out + len, d, (size_t)last + 1);
        len += last + 1;
    }
    out[len] = '\0';
    return len;
}

/* Start a log on an open file, its header already written; digits[] holds each column's format
 * (binary: rows written as raw doubles, digits unused). */
static void csv_log_open(csv_log *log, FILE *file, const unsigned char *digits, int columns, int binary)
{
    log->file = file;
    log->columns = columns;
    log->binary = binary;
    log->used = 0;
    memcpy(log->digits, digits, (size_t)columns);
}

/* Write the buffered rows as text and empty the buffer. */
static void csv_log_flush(csv_log *log)
{
    char line[CSV_MAX_COLUMNS * 32];
    long r;
    int j;
    if (log->file == NULL) {
        return;
    }
    if (log->binary) {
        fwrite(log->values, sizeof(double), (size_t)log->used, log->file);
        log->used = 0;
        return;
    }
    for (r = 0; r < log->used; r += log->columns) {
        const double *row = log->values + r;
        int len = 0;
        for (j = 0; j < log->columns; ++j) {
            if (j > 0) {
                line[len++] = ',';
            }
            if (log->digits[j] == CSV_INT) {
                len += snprintf(line + len, 32, "%d", (int)row[j]);
            } else {
                len += csv_format_g(line + len, row[j], log->digits[j]);
            }
        }
        line[len++] = '\n';
        fwrite(line, 1, (size_t)len, log->file);
    }
    log->used = 0;
}

/* Room for one row (log->columns doubles) in the buffer; write the buffer out first when it is full. */
static double *csv_log_row(csv_log *log)
{
    double *row;
    if (log->used + log->columns > CSV_BUFFER_VALUES) {
        csv_log_flush(log);
    }
    row = log->values + log->used;
    log->used += log->columns;
    return row;
}

/* Write what is buffered and close the file (again: nothing). */
static void csv_log_close(csv_log *log)
{
    if (log->file != NULL) {
        csv_log_flush(log);
        fclose(log->file);
        log->file = NULL;
    }
}

#endif
