/*
 * level_circle: a small external calibrator for vehiclemag, in C (the file protocol of
 * vehiclemag.estimation.calibration.external), to show that firmware-style code can be
 * scored by the bench.
 *
 * Method: the mean gravity direction of the training part defines the horizontal plane in
 * the sensor frame; the readings are projected on it and a circle is fitted by linear least
 * squares (Kasa: u^2 + v^2 = 2 a u + 2 b v + k). The hard iron is the circle's centre in
 * that plane (its vertical component is not observed by a level drive and is left at 0); the
 * soft iron is a scalar gain bringing the circle's radius to the model's horizontal field.
 * A heading needs only the horizontal components, so this is enough for a car that turns
 * about the vertical; it ignores soft-iron anisotropy, which the bench will show.
 *
 * Usage: level_circle INPUT.csv META.json RESULT.json
 * Build: cc -O2 -o level_circle level_circle.c -lm
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAXCOLS 64

static int find_col(char names[][64], int n, const char *want) {
    for (int i = 0; i < n; i++)
        if (strcmp(names[i], want) == 0) return i;
    return -1;
}

static int write_refusal(const char *path, const char *reason) {
    FILE *f = fopen(path, "w");
    if (!f) return 1;
    fprintf(f, "{\"status\": \"refused\", \"reason\": \"%s\"}\n", reason);
    fclose(f);
    return 0;
}

/* the number after "key": in a small JSON text, or NAN when absent or null */
static double json_number(const char *text, const char *key) {
    char pattern[96];
    snprintf(pattern, sizeof pattern, "\"%s\":", key);
    const char *p = strstr(text, pattern);
    if (!p) return NAN;
    p += strlen(pattern);
    while (*p == ' ') p++;
    if (strncmp(p, "null", 4) == 0) return NAN;
    return strtod(p, NULL);
}

/* solve the 3x3 system A x = b by Gaussian elimination with partial pivoting */
static int solve3(double A[3][3], double b[3], double x[3]) {
    for (int c = 0; c < 3; c++) {
        int p = c;
        for (int r = c + 1; r < 3; r++)
            if (fabs(A[r][c]) > fabs(A[p][c])) p = r;
        if (fabs(A[p][c]) < 1e-12) return 1;
        for (int k = 0; k < 3; k++) { double t = A[c][k]; A[c][k] = A[p][k]; A[p][k] = t; }
        double t = b[c]; b[c] = b[p]; b[p] = t;
        for (int r = c + 1; r < 3; r++) {
            double f = A[r][c] / A[c][c];
            for (int k = c; k < 3; k++) A[r][k] -= f * A[c][k];
            b[r] -= f * b[c];
        }
    }
    for (int r = 2; r >= 0; r--) {
        double s = b[r];
        for (int k = r + 1; k < 3; k++) s -= A[r][k] * x[k];
        x[r] = s / A[r][r];
    }
    return 0;
}

int main(int argc, char **argv) {
    if (argc != 4) {
        fprintf(stderr, "usage: %s INPUT.csv META.json RESULT.json\n", argv[0]);
        return 2;
    }
    FILE *in = fopen(argv[1], "r");
    if (!in) { fprintf(stderr, "cannot open %s\n", argv[1]); return 2; }
    static char line[8192];
    char names[MAXCOLS][64];
    int ncol = 0;
    if (!fgets(line, sizeof line, in)) { fprintf(stderr, "%s: empty\n", argv[1]); return 2; }
    for (char *tok = strtok(line, ",\r\n"); tok && ncol < MAXCOLS; tok = strtok(NULL, ",\r\n"))
        snprintf(names[ncol++], 64, "%s", tok);
    const char *want[6] = {"mag_x_uT", "mag_y_uT", "mag_z_uT", "gravity_x", "gravity_y", "gravity_z"};
    int idx[6];
    for (int i = 0; i < 6; i++) {
        idx[i] = find_col(names, ncol, want[i]);
        if (idx[i] < 0) { fprintf(stderr, "%s: no column %s\n", argv[1], want[i]); return 2; }
    }
    size_t cap = 1024, n = 0;
    double *m = malloc(cap * 3 * sizeof *m), g[3] = {0, 0, 0};
    while (fgets(line, sizeof line, in)) {
        double v[MAXCOLS];
        int c = 0;
        char *p = line;
        while (c < ncol) {
            char *end;
            v[c] = strtod(p, &end);
            if (end == p) v[c] = NAN;
            c++;
            p = strchr(end, ',');
            if (!p) break;
            p++;
        }
        if (n == cap) { cap *= 2; m = realloc(m, cap * 3 * sizeof *m); }
        for (int k = 0; k < 3; k++) { m[3 * n + k] = v[idx[k]]; g[k] += v[idx[3 + k]]; }
        n++;
    }
    fclose(in);
    FILE *mf = fopen(argv[2], "r");
    static char meta[65536];
    size_t len = mf ? fread(meta, 1, sizeof meta - 1, mf) : 0;
    meta[len] = 0;
    if (mf) fclose(mf);
    double bh = json_number(meta, "horizontal_uT");
    if (n < 20) return write_refusal(argv[3], "fewer than 20 samples");
    if (!isfinite(bh)) return write_refusal(argv[3], "meta.json has no horizontal Earth field");
    double gn = sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
    for (int k = 0; k < 3; k++) g[k] /= gn;
    /* e1, e2: an orthonormal basis of the plane normal to gravity */
    double a[3] = {fabs(g[0]) < 0.9 ? 1.0 : 0.0, fabs(g[0]) < 0.9 ? 0.0 : 1.0, 0.0};
    double e1[3] = {a[1] * g[2] - a[2] * g[1], a[2] * g[0] - a[0] * g[2], a[0] * g[1] - a[1] * g[0]};
    double e1n = sqrt(e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2]);
    for (int k = 0; k < 3; k++) e1[k] /= e1n;
    double e2[3] = {g[1] * e1[2] - g[2] * e1[1], g[2] * e1[0] - g[0] * e1[2], g[0] * e1[1] - g[1] * e1[0]};
    double A[3][3] = {{0}}, b[3] = {0}, x[3];
    for (size_t i = 0; i < n; i++) {
        const double *mi = m + 3 * i;
        double u = mi[0] * e1[0] + mi[1] * e1[1] + mi[2] * e1[2];
        double w = mi[0] * e2[0] + mi[1] * e2[1] + mi[2] * e2[2];
        double row[3] = {2 * u, 2 * w, 1.0}, rhs = u * u + w * w;
        for (int r = 0; r < 3; r++) {
            b[r] += row[r] * rhs;
            for (int c = 0; c < 3; c++) A[r][c] += row[r] * row[c];
        }
    }
    free(m);
    if (solve3(A, b, x)) return write_refusal(argv[3], "the readings do not span a circle (singular fit)");
    double r2 = x[2] + x[0] * x[0] + x[1] * x[1];
    if (!(r2 > 0)) return write_refusal(argv[3], "no real circle fits the readings");
    double gain = bh / sqrt(r2);
    double c[3];
    for (int k = 0; k < 3; k++) c[k] = x[0] * e1[k] + x[1] * e2[k];
    FILE *out = fopen(argv[3], "w");
    if (!out) { fprintf(stderr, "cannot write %s\n", argv[3]); return 2; }
    fprintf(out, "{\"status\": \"ok\", \"reason\": \"\",\n \"soft_iron_inv\": [[%.17g, 0, 0], [0, %.17g, 0], [0, 0, %.17g]],\n"
                 " \"hard_iron_uT\": [%.17g, %.17g, %.17g]}\n", gain, gain, gain, c[0], c[1], c[2]);
    fclose(out);
    return 0;
}
