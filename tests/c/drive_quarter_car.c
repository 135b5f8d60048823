/*
 * Loads the QuarterCar library with dlopen, resolves every FMI 2.0 function through
 * the official header's function types, and drives a whole run: instantiate, setup,
 * initialization, 1000 steps with a road input, terminate, free. Prints one CSV row
 * per step (time, zr, zs, zu, vs, vu, acc_s) and checks every status on the way.
 *
 * usage: drive_quarter_car LIBRARY GUID STEP_SIZE
 */
#include <dlfcn.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2_resolve.h"

static int failures = 0;
static int log_lines = 0;

static void logger(fmi2ComponentEnvironment env, fmi2String instance, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    (void)env;
    char text[1024];
    va_list args;
    va_start(args, message);
    vsnprintf(text, sizeof text, message, args);
    va_end(args);
    log_lines++;
    fprintf(stderr, "[%s] %s (status %d): %s\n", category, instance, (int)status, text);
}

#define CHECK(call, expected)                                                          \
    do {                                                                               \
        fmi2Status s_ = (call);                                                        \
        if (s_ != (expected)) {                                                        \
            fprintf(stderr, "FAIL line %d: %s returned %d, expected %d\n", __LINE__,   \
                    #call, (int)s_, (int)(expected));                                  \
            failures++;                                                                \
        }                                                                              \
    } while (0)

/* Every function of fmi2Functions.h, resolved by name into its header type. */

int main(int argc, char **argv) {
    if (argc != 4) {
        fprintf(stderr, "usage: %s LIBRARY GUID STEP_SIZE\n", argv[0]);
        return 2;
    }
    const double h = atof(argv[3]);
    void *library = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!library) {
        fprintf(stderr, "dlopen: %s\n", dlerror());
        return 2;
    }
    if (fmi2_resolve(library) != 0) return 1;
    if (strcmp(GetVersion(), fmi2Version) != 0 || strcmp(GetTypesPlatform(), fmi2TypesPlatform) != 0) {
        fprintf(stderr, "version or platform mismatch\n");
        return 1;
    }

    fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, NULL};
    fmi2Component c = Instantiate("c-driver", fmi2CoSimulation, argv[2],
                                  "file:///tmp/quarter%20car/resources", &callbacks,
                                  fmi2False, fmi2False);
    if (!c) {
        fprintf(stderr, "fmi2Instantiate returned NULL\n");
        return 1;
    }
    /* The callbacks struct may go away after instantiation (FMI 2.0.5). */
    memset(&callbacks, 0, sizeof callbacks);

    const fmi2ValueReference vr_ms = 0, vr_zr = 10;
    const fmi2ValueReference outputs[] = {12, 13, 14, 15, 16}; /* zs zu vs vu acc_s */
    const double stop = 1000 * h;
    CHECK(SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2True, stop), fmi2OK);
    const fmi2Real ms = 300.0;
    CHECK(SetReal(c, &vr_ms, 1, &ms), fmi2OK);
    CHECK(EnterInitializationMode(c), fmi2OK);
    CHECK(ExitInitializationMode(c), fmi2OK);

    /* Bad input on the way: an unknown value reference must be refused, not crash;
       it moves the instance to the error state, so use a second instance for that. */
    fmi2Component probe = Instantiate("c-probe", fmi2CoSimulation, argv[2], NULL, &(fmi2CallbackFunctions){logger, NULL, NULL, NULL, NULL}, fmi2False, fmi2False);
    if (!probe) {
        fprintf(stderr, "second fmi2Instantiate returned NULL\n");
        return 1;
    }
    const fmi2ValueReference bad = 4242;
    fmi2Real ignored = 0.0;
    CHECK(SetupExperiment(probe, fmi2False, 0.0, 0.0, fmi2False, 0.0), fmi2OK);
    CHECK(EnterInitializationMode(probe), fmi2OK);
    CHECK(GetReal(probe, &bad, 1, &ignored), fmi2Error);
    CHECK(DoStep(probe, 0.0, h, fmi2True), fmi2Error);
    FreeInstance(probe);
    if (log_lines < 2) {
        fprintf(stderr, "FAIL: the refused calls were not logged\n");
        failures++;
    }

    printf("time,zr,zs,zu,vs,vu,acc_s\n");
    double t = 0.0;
    for (int k = 0; k < 1000; k++) {
        /* a 4 cm bump: half-cosine over 0.2 s starting at 0.1 s */
        const double start = 0.1, length = 0.2;
        double zr = 0.0;
        if (t >= start && t < start + length)
            zr = 0.02 * (1.0 - cos(2.0 * M_PI * (t - start) / length));
        CHECK(SetReal(c, &vr_zr, 1, &zr), fmi2OK);
        CHECK(DoStep(c, t, h, fmi2True), fmi2OK);
        t = (k + 1) * h;
        fmi2Real y[5];
        CHECK(GetReal(c, outputs, 5, y), fmi2OK);
        printf("%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", t, zr, y[0], y[1], y[2], y[3], y[4]);
    }
    fmi2Real last = 0.0;
    fmi2Boolean terminated = fmi2True;
    CHECK(GetRealStatus(c, fmi2LastSuccessfulTime, &last), fmi2OK);
    CHECK(GetBooleanStatus(c, fmi2Terminated, &terminated), fmi2OK);
    if (fabs(last - stop) > 1e-9 || terminated != fmi2False) {
        fprintf(stderr, "FAIL: status getters gave time %g, terminated %d\n", last, terminated);
        failures++;
    }
    CHECK(Terminate(c), fmi2OK);
    FreeInstance(c);
    dlclose(library);
    if (failures) {
        fprintf(stderr, "%d check(s) failed\n", failures);
        return 1;
    }
    return 0;
}
