/*
 * The FMI 3.0 side of the library, driven from C against the official fmi3 headers:
 * every function is resolved by name into its header type.
 *
 *   drive_fmi3 run LIBRARY TOKEN STEP_SIZE
 *       QuarterCar in Co-Simulation: Ms = 300, 1000 steps over a 4 cm bump; one CSV
 *       row per step (time, zr, zs, zu, vs, vu, acc_s), every status checked.
 *   drive_fmi3 hostile LIBRARY TOKEN
 *       The hostile catalogue for FMI 3.0: each case on a fresh instance, its status
 *       checked against the expected one; one line "case status" per case on stdout.
 *
 * Exit status 0 when every check passed, 1 when one failed, 2 on a usage error.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi3_resolve.h"

#define VR_MS 0
#define VR_ZR 10
#define VR_ZS 12
#define VR_TIME 78 /* the independent variable: one past the table */
#define NX 12      /* continuous states: 4 mechanical, 8 of the Wk comfort weighting */

static int failures = 0;
static int log_lines = 0;

static void logger(fmi3InstanceEnvironment env, fmi3Status status, fmi3String category,
                   fmi3String message) {
    (void)env;
    log_lines++;
    fprintf(stderr, "[%s] (status %d): %s\n", category ? category : "(null)", (int)status,
            message ? message : "(null)");
}

#define CHECK(call, expected)                                                            \
    do {                                                                                 \
        fmi3Status s_ = (call);                                                          \
        if (s_ != (expected)) {                                                          \
            fprintf(stderr, "FAIL line %d: %s returned %d, expected %d\n", __LINE__,     \
                    #call, (int)s_, (int)(expected));                                    \
            failures++;                                                                  \
        }                                                                                \
    } while (0)

static const char *token;

static fmi3Instance co_simulation(const char *name) {
    return InstantiateCoSimulation(name, token, "/tmp/quarter car/resources/", fmi3False,
                                   fmi3False, fmi3False, fmi3False, NULL, 0, NULL, logger,
                                   NULL);
}

static fmi3Instance model_exchange(const char *name) {
    return InstantiateModelExchange(name, token, NULL, fmi3False, fmi3False, NULL, logger);
}

/* A Co-Simulation instance after initialization, stop time 1 s. */
static fmi3Instance stepping(void) {
    fmi3Instance c = co_simulation("hostile");
    if (!c) {
        fprintf(stderr, "FAIL: fmi3InstantiateCoSimulation returned NULL\n");
        exit(1);
    }
    CHECK(EnterInitializationMode(c, fmi3False, 0.0, 0.0, fmi3True, 1.0), fmi3OK);
    CHECK(ExitInitializationMode(c), fmi3OK);
    return c;
}

static int run(double h) {
    fmi3Instance c = co_simulation("c-driver");
    if (!c) {
        fprintf(stderr, "fmi3InstantiateCoSimulation returned NULL\n");
        return 1;
    }
    const fmi3ValueReference vr_ms = VR_MS, vr_zr = VR_ZR, vr_time = VR_TIME;
    const fmi3ValueReference outputs[] = {12, 13, 14, 15, 16}; /* zs zu vs vu acc_s */
    const double stop = 1000 * h;
    const fmi3Float64 ms = 300.0;
    CHECK(SetFloat64(c, &vr_ms, 1, &ms, 1), fmi3OK);
    CHECK(EnterInitializationMode(c, fmi3False, 0.0, 0.0, fmi3True, stop), fmi3OK);
    CHECK(ExitInitializationMode(c), fmi3OK);
    printf("time,zr,zs,zu,vs,vu,acc_s\n");
    double t = 0.0;
    for (int k = 0; k < 1000; k++) {
        /* a 4 cm bump: half-cosine over 0.2 s starting at 0.1 s */
        const double start = 0.1, length = 0.2;
        double zr = 0.0;
        if (t >= start && t < start + length)
            zr = 0.02 * (1.0 - cos(2.0 * M_PI * (t - start) / length));
        CHECK(SetFloat64(c, &vr_zr, 1, &zr, 1), fmi3OK);
        fmi3Boolean event = fmi3True, terminate = fmi3True, early = fmi3True;
        fmi3Float64 last = -1.0;
        CHECK(DoStep(c, t, h, fmi3True, &event, &terminate, &early, &last), fmi3OK);
        t = (k + 1) * h;
        if (event || terminate || early || fabs(last - t) > 1e-12) {
            fprintf(stderr, "FAIL: fmi3DoStep gave event %d terminate %d early %d last %g\n",
                    event, terminate, early, last);
            failures++;
        }
        fmi3Float64 y[5], now = -1.0;
        CHECK(GetFloat64(c, outputs, 5, y, 5), fmi3OK);
        CHECK(GetFloat64(c, &vr_time, 1, &now, 1), fmi3OK);
        if (now != last) {
            fprintf(stderr, "FAIL: time reads %g after a step to %g\n", now, last);
            failures++;
        }
        printf("%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", t, zr, y[0], y[1], y[2], y[3],
               y[4]);
    }
    CHECK(Terminate(c), fmi3OK);
    FreeInstance(c);
    return 0;
}

/* One hostile case: its name and the status the call must return. */
#define CASE(name, call, expected)                                                       \
    do {                                                                                 \
        fmi3Status s_ = (call);                                                          \
        printf("%s %d\n", name, (int)s_);                                                \
        if (s_ != (expected)) {                                                          \
            fprintf(stderr, "FAIL case %s: returned %d, expected %d\n", name, (int)s_,   \
                    (int)(expected));                                                    \
            failures++;                                                                  \
        }                                                                                \
    } while (0)

#define NULL_INSTANCE(name, call)                                                        \
    do {                                                                                 \
        fmi3Instance i_ = (call);                                                        \
        printf("%s %s\n", name, i_ ? "instance" : "NULL");                               \
        if (i_) {                                                                        \
            fprintf(stderr, "FAIL case %s: an instance was made\n", name);               \
            failures++;                                                                  \
            FreeInstance(i_);                                                            \
        }                                                                                \
    } while (0)

static int hostile(void) {
    const fmi3ValueReference ms = VR_MS, zs = VR_ZS, zr = VR_ZR, time_vr = VR_TIME;
    const fmi3ValueReference unknown = 4242;
    fmi3Float64 value = 0.0, two[2] = {0.0, 0.0};
    fmi3Boolean flag = fmi3False;
    fmi3Instance c;

    NULL_INSTANCE("instantiate-wrong-token",
                  InstantiateCoSimulation("x", "{not-a-token}", NULL, fmi3False, fmi3False,
                                          fmi3False, fmi3False, NULL, 0, NULL, logger, NULL));
    NULL_INSTANCE("instantiate-null-name",
                  InstantiateCoSimulation(NULL, token, NULL, fmi3False, fmi3False, fmi3False,
                                          fmi3False, NULL, 0, NULL, logger, NULL));
    NULL_INSTANCE("instantiate-event-mode",
                  InstantiateCoSimulation("x", token, NULL, fmi3False, fmi3False, fmi3True,
                                          fmi3False, NULL, 0, NULL, logger, NULL));
    NULL_INSTANCE("instantiate-intermediate-variables",
                  InstantiateCoSimulation("x", token, NULL, fmi3False, fmi3False, fmi3False,
                                          fmi3False, &zs, 1, NULL, logger, NULL));
    NULL_INSTANCE("instantiate-scheduled-execution",
                  InstantiateScheduledExecution("x", token, NULL, fmi3False, fmi3False, NULL,
                                                logger, NULL, NULL, NULL));
    NULL_INSTANCE("instantiate-no-logger",
                  InstantiateModelExchange("x", "{}", NULL, fmi3False, fmi3False, NULL, NULL));

    CASE("null-instance", DoStep(NULL, 0.0, 0.1, fmi3True, &flag, &flag, &flag, &value),
         fmi3Error);
    FreeInstance(NULL);

    c = co_simulation("hostile");
    CASE("step-before-initialization",
         DoStep(c, 0.0, 0.1, fmi3True, &flag, &flag, &flag, &value), fmi3Error);
    FreeInstance(c);

    c = co_simulation("hostile");
    CASE("start-time-nan", EnterInitializationMode(c, fmi3False, 0.0, NAN, fmi3False, 0.0),
         fmi3Error);
    FreeInstance(c);

    c = co_simulation("hostile");
    const fmi3Float64 nan = NAN;
    CASE("set-parameter-nan", SetFloat64(c, &ms, 1, &nan, 1), fmi3Error);
    FreeInstance(c);

    c = co_simulation("hostile");
    const fmi3Float64 zero = 0.0;
    CASE("set-mass-zero", SetFloat64(c, &ms, 1, &zero, 1), fmi3OK);
    CASE("enter-initialization-mass-zero",
         EnterInitializationMode(c, fmi3False, 0.0, 0.0, fmi3False, 0.0), fmi3OK);
    CASE("exit-initialization-mass-zero", ExitInitializationMode(c), fmi3Error);
    FreeInstance(c);

    c = stepping();
    CASE("get-unknown-reference", GetFloat64(c, &unknown, 1, &value, 1), fmi3Error);
    CASE("get-after-error-still-answers", GetFloat64(c, &zs, 1, &value, 1), fmi3OK);
    CASE("step-after-error", DoStep(c, 0.0, 0.1, fmi3True, &flag, &flag, &flag, &value),
         fmi3Error);
    FreeInstance(c);

    c = stepping();
    CASE("get-n-values-mismatch", GetFloat64(c, &zs, 1, two, 2), fmi3Error);
    FreeInstance(c);

    c = stepping();
    CASE("get-null-values", GetFloat64(c, &zs, 1, NULL, 1), fmi3Error);
    FreeInstance(c);

    c = stepping();
    CASE("set-time-variable", SetFloat64(c, &time_vr, 1, &zero, 1), fmi3Error);
    FreeInstance(c);

    c = stepping();
    CASE("set-output", SetFloat64(c, &zs, 1, &zero, 1), fmi3Error);
    FreeInstance(c);

    c = stepping();
    fmi3Int8 small = 0;
    CASE("get-int8-of-float64", GetInt8(c, &zs, 1, &small, 1), fmi3Error);
    FreeInstance(c);

    c = stepping();
    fmi3Int32 integer = 0;
    CASE("get-int32-of-float64", GetInt32(c, &zr, 1, &integer, 1), fmi3Error);
    FreeInstance(c);

    c = stepping();
    CASE("get-no-values", GetUInt64(c, NULL, 0, NULL, 0), fmi3OK);
    FreeInstance(c);

    c = stepping();
    CASE("step-negative", DoStep(c, 0.0, -0.1, fmi3True, &flag, &flag, &flag, &value),
         fmi3Error);
    FreeInstance(c);

    c = stepping();
    CASE("step-past-stop", DoStep(c, 0.0, 2.0, fmi3True, &flag, &flag, &flag, &value),
         fmi3Error);
    FreeInstance(c);

    c = stepping();
    CASE("step-wrong-time", DoStep(c, 0.5, 0.1, fmi3True, &flag, &flag, &flag, &value),
         fmi3Error);
    FreeInstance(c);

    c = stepping();
    CASE("step-null-last-time", DoStep(c, 0.0, 0.1, fmi3True, &flag, &flag, &flag, NULL),
         fmi3Error);
    FreeInstance(c);

    c = stepping();
    CASE("continuous-states-in-co-simulation", SetContinuousStates(c, two, 2), fmi3Error);
    FreeInstance(c);

    c = stepping();
    CASE("update-discrete-states-in-co-simulation",
         UpdateDiscreteStates(c, &flag, &flag, &flag, &flag, &flag, &value), fmi3Error);
    FreeInstance(c);

    c = stepping();
    CASE("enter-step-mode", EnterStepMode(c), fmi3Error);
    FreeInstance(c);

    c = stepping();
    CASE("configuration-mode", EnterConfigurationMode(c), fmi3Error);
    FreeInstance(c);

    c = stepping();
    fmi3Clock tick = fmi3False;
    CASE("get-clock", GetClock(c, &zs, 1, &tick), fmi3Error);
    FreeInstance(c);

    c = stepping();
    const fmi3String unknown_category = "logNothing";
    CASE("unknown-log-category", SetDebugLogging(c, fmi3True, 1, &unknown_category), fmi3Error);
    FreeInstance(c);

    c = stepping();
    const fmi3Int32 order_two = 2;
    CASE("output-derivative-order-2", GetOutputDerivatives(c, &zs, 1, &order_two, &value, 1),
         fmi3Error);
    FreeInstance(c);

    c = stepping();
    const fmi3Float64 seed = 1.0;
    CASE("directional-n-seed-mismatch",
         GetDirectionalDerivative(c, &zs, 1, &zr, 1, &seed, 2, &value, 1), fmi3Error);
    FreeInstance(c);

    c = stepping();
    CASE("adjoint-known-parameter",
         GetAdjointDerivative(c, &zs, 1, &ms, 1, &seed, 1, &value, 1), fmi3Error);
    FreeInstance(c);

    c = stepping();
    const fmi3Byte garbage[64] = {'S', 'F', 'M', 'U', 'S', 'T', 'A', 'T'};
    fmi3FMUState state = NULL;
    CASE("deserialize-garbage", DeserializeFMUState(c, garbage, sizeof garbage, &state),
         fmi3Error);
    CASE("set-foreign-state", SetFMUState(c, (fmi3FMUState)garbage), fmi3Error);
    CASE("still-steps-after-refused-states",
         DoStep(c, 0.0, 0.1, fmi3True, &flag, &flag, &flag, &value), fmi3OK);
    FreeInstance(c);

    c = model_exchange("hostile-me");
    CASE("me-enter-initialization", EnterInitializationMode(c, fmi3False, 0.0, 0.0, fmi3False, 0.0), fmi3OK);
    CASE("me-exit-initialization", ExitInitializationMode(c), fmi3OK);
    size_t nx = 0;
    CASE("me-number-of-states", GetNumberOfContinuousStates(c, &nx), fmi3OK);
    if (nx != NX) {
        fprintf(stderr, "FAIL: %zu continuous states, expected %d\n", nx, NX);
        failures++;
    }
    CASE("me-do-step", DoStep(c, 0.0, 0.1, fmi3True, &flag, &flag, &flag, &value), fmi3Error);
    FreeInstance(c);

    c = model_exchange("hostile-me");
    CASE("me-enter-initialization", EnterInitializationMode(c, fmi3False, 0.0, 0.0, fmi3False, 0.0), fmi3OK);
    CASE("me-exit-initialization", ExitInitializationMode(c), fmi3OK);
    CASE("me-continuous-time", EnterContinuousTimeMode(c), fmi3OK);
    CASE("me-states-wrong-count", SetContinuousStates(c, two, 2), fmi3Error);
    FreeInstance(c);

    c = model_exchange("hostile-me");
    CASE("me-enter-initialization", EnterInitializationMode(c, fmi3False, 0.0, 0.0, fmi3False, 0.0), fmi3OK);
    CASE("me-exit-initialization", ExitInitializationMode(c), fmi3OK);
    CASE("me-derivatives-null", GetContinuousStateDerivatives(c, NULL, NX), fmi3Error);
    FreeInstance(c);

    c = model_exchange("hostile-me");
    CASE("me-enter-initialization", EnterInitializationMode(c, fmi3False, 0.0, 0.0, fmi3False, 0.0), fmi3OK);
    CASE("me-exit-initialization", ExitInitializationMode(c), fmi3OK);
    CASE("me-set-time-inf", SetTime(c, INFINITY), fmi3Error);
    FreeInstance(c);

    if (log_lines < 30) {
        fprintf(stderr, "FAIL: only %d refused calls were logged\n", log_lines);
        failures++;
    }
    return 0;
}

int main(int argc, char **argv) {
    int run_mode = argc == 5 && strcmp(argv[1], "run") == 0;
    int hostile_mode = argc == 4 && strcmp(argv[1], "hostile") == 0;
    if (!run_mode && !hostile_mode) {
        fprintf(stderr, "usage: %s run LIBRARY TOKEN STEP_SIZE | hostile LIBRARY TOKEN\n",
                argv[0]);
        return 2;
    }
    void *library = dlopen(argv[2], RTLD_NOW | RTLD_LOCAL);
    if (!library) {
        fprintf(stderr, "dlopen: %s\n", dlerror());
        return 2;
    }
    if (fmi3_resolve(library) != 0) return 1;
    if (strcmp(GetVersion(), fmi3Version) != 0) {
        fprintf(stderr, "version mismatch: %s\n", GetVersion());
        return 1;
    }
    token = argv[3];
    int status = run_mode ? run(atof(argv[4])) : hostile();
    dlclose(library);
    if (status != 0 || failures) {
        fprintf(stderr, "%d check(s) failed\n", failures);
        return 1;
    }
    return 0;
}
