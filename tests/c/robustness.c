/*
 * Robustness of one model of the library, compiled against the official FMI 2.0 headers:
 *
 *   robustness LIBRARY GUID hostile        the hostile-input catalogue
 *   robustness LIBRARY GUID cycles N       N instantiate/initialize/step/free cycles
 *   robustness LIBRARY GUID threads N      N threads, each its own instance, against serial
 *   robustness LIBRARY GUID instances N    N live instances stepped round robin
 *
 * Each mode prints one summary line and exits non-zero on any failed check. Meant to
 * run under valgrind memcheck as well as on its own. The model is QuarterCar unless
 * ROBUSTNESS_LAYOUT gives another's value references, comma-separated: a mass
 * parameter, a stiffness that must be > 0, a damping (refused at -1), the road input, a
 * second input, the first of the contiguous outputs, their number, the number of
 * variables, two parameters refused at 0 and one refused at -2, and optionally the
 * number of continuous states (Model Exchange), then 1 if the mass is fixed (0: tunable)
 * and 1 if the model has Model Exchange (0: Co-Simulation only, whose instantiation as
 * Model Exchange must be refused with a message). ROBUSTNESS_SETUP, if set, gives
 * parameters that every Co-Simulation instance from ready() takes in initialization
 * mode (switched effects, say), comma-separated as r:VR=VALUE (Real) or b:VR=0|1
 * (Boolean).
 */
#include <dlfcn.h>
#include <limits.h>
#include <math.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2_resolve.h"


#ifdef _WIN32
/* No alarm() on Windows: the test's own timeout ends a hang there. */
static void watchdog(unsigned seconds) { (void)seconds; }
#else
#include <unistd.h>
/* A call that does not return within `seconds` ends the program (0: no limit). */
static void watchdog(unsigned seconds) { alarm(seconds); }
#endif

static const char *guid;
static int cases = 0, failed = 0;
static _Thread_local int logged = 0;
static _Thread_local char last_message[1024];

static void logger(fmi2ComponentEnvironment env, fmi2String instance, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    (void)env; (void)instance; (void)status; (void)category;
    va_list args;
    va_start(args, message);
    vsnprintf(last_message, sizeof last_message, message, args);
    va_end(args);
    logged++;
}

static const fmi2CallbackFunctions callbacks = {logger, NULL, NULL, NULL, NULL};

/* One catalogue case: the status must be as expected, and a refusal must be logged. */
static void expect(const char *what, int line, fmi2Status got, fmi2Status want, int logs_before) {
    cases++;
    int needs_log = want == fmi2Error && logs_before >= 0;
    if (got != want || (needs_log && logged == logs_before)) {
        failed++;
        fprintf(stderr, "FAIL line %d: %s returned %d, expected %d%s\n", line, what, (int)got,
                (int)want, (needs_log && logged == logs_before) ? " (and nothing was logged)" : "");
    }
}
#define EXPECT(call, want)                                  \
    do {                                                    \
        int before_ = logged;                               \
        fmi2Status got_ = (call);                           \
        expect(#call, __LINE__, got_, (want), before_);     \
    } while (0)
/* For a NULL instance there is no logger to log to. */
#define EXPECT_SILENT(call, want) expect(#call, __LINE__, (call), (want), -1)
#define CHECK(cond)                                                            \
    do {                                                                       \
        cases++;                                                               \
        if (!(cond)) {                                                         \
            failed++;                                                          \
            fprintf(stderr, "FAIL line %d: %s\n", __LINE__, #cond);            \
        }                                                                      \
    } while (0)

/* The model's layout (QuarterCar's by default; see ROBUSTNESS_LAYOUT). */
enum { MAX_OUT = 64 };
static fmi2ValueReference VR_MS = 0, VR_KT = 4, VR_BS = 3, VR_ZR = 10, VR_FA = 11, VR_ZS = 12;
static size_t N_OUT = 10;
static fmi2ValueReference N_VARS = 35;
/* Continuous states for Model Exchange. */
enum { MAX_STATES = 64 };
static size_t NX = 4;
/* Three more parameters refused at 0, 0 and -2 when initialization ends. */
static fmi2ValueReference VR_ZERO_A = 1, VR_ZERO_B = 2, VR_NEGATIVE = 5;
/* Whether the mass is a fixed parameter, and whether the model has Model Exchange. */
static int MASS_FIXED = 1, HAS_ME = 1;

static int read_layout(const char *text) {
    unsigned long v[14];
    v[11] = NX;
    v[12] = 1;
    v[13] = 1;
    int n = sscanf(text, "%lu,%lu,%lu,%lu,%lu,%lu,%lu,%lu,%lu,%lu,%lu,%lu,%lu,%lu", &v[0], &v[1], &v[2],
                   &v[3], &v[4], &v[5], &v[6], &v[7], &v[8], &v[9], &v[10], &v[11], &v[12], &v[13]);
    if (n < 11 || n == 13 || v[6] == 0 || v[6] > MAX_OUT || v[11] > MAX_STATES || v[12] > 1 || v[13] > 1) {
        fprintf(stderr, "ROBUSTNESS_LAYOUT must be 11, 12 or 14 comma-separated numbers, outputs 1..%d, "
                        "states 0..%d, the last two 0 or 1\n", MAX_OUT, MAX_STATES);
        return 0;
    }
    MASS_FIXED = (int)v[12];
    HAS_ME = (int)v[13];
    VR_MS = v[0]; VR_KT = v[1]; VR_BS = v[2]; VR_ZR = v[3]; VR_FA = v[4]; VR_ZS = v[5];
    N_OUT = v[6]; N_VARS = v[7]; VR_ZERO_A = v[8]; VR_ZERO_B = v[9]; VR_NEGATIVE = v[10];
    NX = v[11];
    return 1;
}

/* Parameters every ready() instance takes (ROBUSTNESS_SETUP). */
enum { MAX_SETUP = 32 };
static int n_setup = 0;
static char setup_kind[MAX_SETUP];
static fmi2ValueReference setup_vr[MAX_SETUP];
static double setup_value[MAX_SETUP];

static int read_setup(const char *text) {
    while (*text) {
        char kind;
        unsigned long vr;
        double value;
        int used = 0;
        if (n_setup == MAX_SETUP || sscanf(text, "%c:%lu=%lf%n", &kind, &vr, &value, &used) != 3 ||
            (kind != 'r' && kind != 'b')) {
            fprintf(stderr, "ROBUSTNESS_SETUP must be up to %d entries r:VR=VALUE or b:VR=0|1, "
                            "comma-separated\n", MAX_SETUP);
            return 0;
        }
        setup_kind[n_setup] = kind;
        setup_vr[n_setup] = (fmi2ValueReference)vr;
        setup_value[n_setup] = value;
        n_setup++;
        text += used;
        if (*text == ',') text++;
    }
    return 1;
}

static void apply_setup(fmi2Component c) {
    for (int i = 0; i < n_setup; i++) {
        fmi2Status status;
        if (setup_kind[i] == 'b') {
            fmi2Boolean on = setup_value[i] != 0.0;
            status = SetBoolean(c, &setup_vr[i], 1, &on);
        } else {
            status = SetReal(c, &setup_vr[i], 1, &setup_value[i]);
        }
        if (status != fmi2OK) {
            failed++;
            fprintf(stderr, "FAIL: ROBUSTNESS_SETUP entry %d (value reference %u) refused\n", i,
                    (unsigned)setup_vr[i]);
        }
    }
}

/* The value references of the outputs. */
static void output_refs(fmi2ValueReference *out) {
    for (size_t i = 0; i < N_OUT; i++) out[i] = VR_ZS + (fmi2ValueReference)i;
}

static fmi2Component make(const char *name) {
    return Instantiate(name, fmi2CoSimulation, guid, NULL, &callbacks, fmi2False, fmi2False);
}

/* A Model Exchange instance, initialized and in continuous-time mode at t = 0. */
static fmi2Component ready_me(void) {
    fmi2Component c = Instantiate("me", fmi2ModelExchange, guid, NULL, &callbacks, fmi2False, fmi2False);
    if (!c) return NULL;
    SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2True, 10.0);
    EnterInitializationMode(c);
    ExitInitializationMode(c);
    EnterContinuousTimeMode(c);
    return c;
}

/* Instantiated, set up with stop time 10 s, initialized: step complete at t = 0. */
static fmi2Component ready(void) {
    fmi2Component c = make("ready");
    if (!c) return NULL;
    SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2True, 10.0);
    EnterInitializationMode(c);
    apply_setup(c);
    ExitInitializationMode(c);
    return c;
}

static double road(int k, int variant) { return 0.01 * (1 + variant) * sin(0.01 * k * (1 + variant)); }

/* n steps of h with a road input; outputs after the last step into y. */
static int run(fmi2Component c, int n, double h, int variant, double *y) {
    const fmi2ValueReference zr = VR_ZR;
    fmi2ValueReference out[MAX_OUT];
    output_refs(out);
    for (int k = 0; k < n; k++) {
        double value = road(k, variant);
        if (SetReal(c, &zr, 1, &value) != fmi2OK) return 0;
        if (DoStep(c, k * h, h, fmi2True) != fmi2OK) return 0;
    }
    return GetReal(c, out, N_OUT, y) == fmi2OK;
}

static void hostile(void) {
    fmi2ValueReference vr[3] = {VR_ZS, VR_ZS, VR_ZS};
    fmi2Real real[3] = {0};
    fmi2Integer integer[3] = {0};
    fmi2Boolean boolean[3] = {0};
    fmi2String string[3] = {0};
    fmi2FMUstate state = NULL;
    size_t size = 0;
    fmi2Status status_value;
    fmi2Real real_status;
    fmi2Integer integer_status;
    fmi2Boolean boolean_status;
    fmi2String string_status;
    fmi2EventInfo info;

    /* NULL instance: every function refuses without crashing. */
    EXPECT_SILENT(SetDebugLogging(NULL, fmi2True, 0, NULL), fmi2Error);
    EXPECT_SILENT(SetupExperiment(NULL, fmi2False, 0, 0, fmi2False, 0), fmi2Error);
    EXPECT_SILENT(EnterInitializationMode(NULL), fmi2Error);
    EXPECT_SILENT(ExitInitializationMode(NULL), fmi2Error);
    EXPECT_SILENT(Terminate(NULL), fmi2Error);
    EXPECT_SILENT(Reset(NULL), fmi2Error);
    EXPECT_SILENT(GetReal(NULL, vr, 1, real), fmi2Error);
    EXPECT_SILENT(SetReal(NULL, vr, 1, real), fmi2Error);
    EXPECT_SILENT(GetInteger(NULL, vr, 1, integer), fmi2Error);
    EXPECT_SILENT(SetBoolean(NULL, vr, 1, boolean), fmi2Error);
    EXPECT_SILENT(GetString(NULL, vr, 1, string), fmi2Error);
    EXPECT_SILENT(GetFMUstate(NULL, &state), fmi2Error);
    EXPECT_SILENT(DoStep(NULL, 0, 0.1, fmi2True), fmi2Error);
    EXPECT_SILENT(CancelStep(NULL), fmi2Error);
    EXPECT_SILENT(GetRealStatus(NULL, fmi2LastSuccessfulTime, &real_status), fmi2Error);
    EXPECT_SILENT(EnterEventMode(NULL), fmi2Error);
    EXPECT_SILENT(NewDiscreteStates(NULL, &info), fmi2Error);
    FreeInstance(NULL);

    /* Instantiation. */
    CHECK(Instantiate("x", fmi2CoSimulation, "{wrong}", NULL, &callbacks, 0, 0) == NULL);
    CHECK(Instantiate("x", fmi2CoSimulation, NULL, NULL, &callbacks, 0, 0) == NULL);
    {
        int before = logged;
        fmi2Component me = Instantiate("x", fmi2ModelExchange, guid, NULL, &callbacks, 0, 0);
        if (HAS_ME) {
            CHECK(me != NULL);
        } else {
            CHECK(me == NULL && logged > before && strstr(last_message, "Co-Simulation only") != NULL);
        }
        if (me) FreeInstance(me);
    }
    CHECK(Instantiate("x", (fmi2Type)7, guid, NULL, &callbacks, 0, 0) == NULL);
    CHECK(Instantiate(NULL, fmi2CoSimulation, guid, NULL, &callbacks, 0, 0) == NULL);
    CHECK(strstr(last_message, "instanceName is NULL") != NULL);
    {
        static char long_name[10001];
        memset(long_name, 'q', sizeof long_name - 1);
        const char *names[] = {"", long_name, "Fahrwerk \xc3\xbc \xe2\x88\x9e", "tab\tand\nnewline"};
        const char *locations[] = {NULL, "", "file:///tmp/a%20b/resources", "not a uri", "file://host/share/x"};
        fmi2CallbackFunctions no_logger = {NULL, NULL, NULL, NULL, NULL};
        for (int i = 0; i < 4; i++) {
            for (int j = 0; j < 5; j++) {
                fmi2Component c = Instantiate(names[i], fmi2CoSimulation, guid, locations[j],
                                              j % 2 ? &no_logger : &callbacks, fmi2True, j == 4);
                CHECK(c != NULL);
                if (c) FreeInstance(c);
            }
        }
        fmi2Component c = Instantiate("null callbacks", fmi2CoSimulation, guid, NULL, NULL, 0, 0);
        CHECK(c != NULL);
        if (c) {
            EXPECT_SILENT(DoStep(c, 0, 0.1, fmi2True), fmi2Error); /* nobody to log to */
            FreeInstance(c);
        }
    }

    fmi2Component c = ready();
    CHECK(c != NULL);
    if (!c) return;

    /* NULL arrays with nvr > 0; NULL arrays with nvr = 0 are fine. */
    EXPECT(GetReal(c, NULL, 0, NULL), fmi2OK);
    EXPECT(SetReal(c, NULL, 0, NULL), fmi2OK);
    EXPECT(GetInteger(c, NULL, 0, NULL), fmi2OK);
    EXPECT(SetInteger(c, NULL, 0, NULL), fmi2OK);
    EXPECT(GetBoolean(c, NULL, 0, NULL), fmi2OK);
    EXPECT(SetBoolean(c, NULL, 0, NULL), fmi2OK);
    EXPECT(GetString(c, NULL, 0, NULL), fmi2OK);
    EXPECT(SetString(c, NULL, 0, NULL), fmi2OK);
    EXPECT(SetRealInputDerivatives(c, NULL, 0, NULL, NULL), fmi2OK);
    EXPECT(GetRealOutputDerivatives(c, NULL, 0, NULL, NULL), fmi2OK);
    /* Repeated value references: each read gets the value; the last write wins. */
    EXPECT(GetReal(c, vr, 3, real), fmi2OK);
    CHECK(real[0] == real[1] && real[1] == real[2]);
    {
        fmi2ValueReference twice[2] = {VR_ZR, VR_ZR};
        fmi2Real values[2] = {0.1, 0.2}, back = 0;
        fmi2ValueReference zr = VR_ZR;
        EXPECT(SetReal(c, twice, 2, values), fmi2OK);
        EXPECT(GetReal(c, &zr, 1, &back), fmi2OK);
        CHECK(back == 0.2);
    }
    FreeInstance(c);

    struct { const char *label; int kind; } refusals[] = {
        {"GetReal NULL vr", 0}, {"GetReal NULL value", 1}, {"SetReal NULL value", 2},
        {"GetInteger NULL", 3}, {"SetBoolean NULL", 4}, {"GetString NULL", 5},
        {"SetString NULL", 6}, {"SetRealInputDerivatives NULL", 7},
        {"GetRealOutputDerivatives NULL", 8}, {"unknown vr past the table", 9}, {"unknown vr UINT_MAX", 10},
        {"GetInteger on Real", 11}, {"SetInteger on Real", 12}, {"GetBoolean on Real", 13},
        {"SetBoolean on Real", 14}, {"GetString on Real", 15}, {"NaN input", 16},
        {"+inf input", 17}, {"-inf input", 18}, {"fixed parameter after init", 19},
        {"output set", 20}, {"communication point mismatch", 21}, {"step 0", 22},
        {"step -1", 23}, {"step NaN", 24}, {"step inf", 25}, {"step huge", 26},
        {"past stop time", 27}, {"derivative order 0", 28}, {"derivative order 2", 29},
        {"output derivative order 2", 30}, {"SetFMUstate NULL", 31}, {"FreeFMUstate NULL slot", 32},
        {"status NULL value", 33}, {"unknown log category", 34}, {"NULL categories", 35},
        {"Model Exchange call", 36}, {"CancelStep", 37}, {"directional derivative of an input", 38},
        {"serialize into a short buffer", 39}, {"NaN communication point", 40},
        {"directional derivative by an output", 41}, {"directional derivative NaN seed", 42},
        {"directional derivative NULL unknowns", 43}, {"directional derivative NULL seed", 44},
        {"directional derivative unknown known", 45},
    };
    for (size_t i = 0; i < sizeof refusals / sizeof refusals[0]; i++) {
        fmi2Component r = ready();
        fmi2ValueReference one = VR_ZR, bad = N_VARS, worst = UINT_MAX, out = VR_ZS, ms = VR_MS;
        fmi2Integer order0 = 0, order2 = 2;
        fmi2Real nan_ = NAN, inf_ = INFINITY, ninf = -INFINITY, value = 1.0;
        const char *unknown_category = "logNonsense";
        fmi2Status got = fmi2OK;
        int before = logged;
        switch (refusals[i].kind) {
        case 0: got = GetReal(r, NULL, 2, real); break;
        case 1: got = GetReal(r, vr, 2, NULL); break;
        case 2: got = SetReal(r, &one, 1, NULL); break;
        case 3: got = GetInteger(r, NULL, 1, integer); break;
        case 4: got = SetBoolean(r, &one, 1, NULL); break;
        case 5: got = GetString(r, NULL, 1, string); break;
        case 6: got = SetString(r, &one, 1, NULL); break;
        case 7: got = SetRealInputDerivatives(r, &one, 1, NULL, &value); break;
        case 8: got = GetRealOutputDerivatives(r, &out, 1, &order0, NULL); break;
        case 9: got = GetReal(r, &bad, 1, real); break;
        case 10: got = SetReal(r, &worst, 1, &value); break;
        case 11: got = GetInteger(r, &out, 1, integer); break;
        case 12: got = SetInteger(r, &one, 1, integer); break;
        case 13: got = GetBoolean(r, &out, 1, boolean); break;
        case 14: got = SetBoolean(r, &one, 1, boolean); break;
        case 15: got = GetString(r, &out, 1, string); break;
        case 16: got = SetReal(r, &one, 1, &nan_); break;
        case 17: got = SetReal(r, &one, 1, &inf_); break;
        case 18: got = SetReal(r, &one, 1, &ninf); break;
        case 19: got = SetReal(r, &ms, 1, &value); break;
        case 20: got = SetReal(r, &out, 1, &value); break;
        case 21: got = DoStep(r, 0.5, 0.1, fmi2True); break;
        case 22: got = DoStep(r, 0.0, 0.0, fmi2True); break;
        case 23: got = DoStep(r, 0.0, -1.0, fmi2True); break;
        case 24: got = DoStep(r, 0.0, NAN, fmi2True); break;
        case 25: got = DoStep(r, 0.0, INFINITY, fmi2True); break;
        case 26: got = DoStep(r, 0.0, 1e300, fmi2True); break;
        case 27: got = DoStep(r, 0.0, 10.5, fmi2True); break;
        case 28: got = SetRealInputDerivatives(r, &one, 1, &order0, &value); break;
        case 29: got = SetRealInputDerivatives(r, &one, 1, &order2, &value); break;
        case 30: got = GetRealOutputDerivatives(r, &out, 1, &order2, real); break;
        case 31: got = SetFMUstate(r, NULL); break;
        case 32: got = FreeFMUstate(r, NULL); break;
        case 33: got = GetRealStatus(r, fmi2LastSuccessfulTime, NULL); break;
        case 34: got = SetDebugLogging(r, fmi2True, 1, &unknown_category); break;
        case 35: got = SetDebugLogging(r, fmi2True, 2, NULL); break;
        case 36: got = GetDerivatives(r, real, 3); break;
        case 37: got = CancelStep(r); break;
        case 38: got = GetDirectionalDerivative(r, &one, 1, &one, 1, &value, real); break;
        case 41: got = GetDirectionalDerivative(r, &out, 1, &out, 1, &value, real); break;
        case 42: got = GetDirectionalDerivative(r, &out, 1, &one, 1, &nan_, real); break;
        case 43: got = GetDirectionalDerivative(r, NULL, 1, &one, 1, &value, real); break;
        case 44: got = GetDirectionalDerivative(r, &out, 1, &one, 1, NULL, real); break;
        case 45: got = GetDirectionalDerivative(r, &out, 1, &worst, 1, &value, real); break;
        case 39: {
            char tiny[4];
            GetFMUstate(r, &state);
            got = SerializeFMUstate(r, state, tiny, sizeof tiny);
            break;
        }
        case 40: got = DoStep(r, NAN, 0.1, fmi2True); break;
        }
        /* A tunable mass takes a new value between steps. */
        fmi2Status want = refusals[i].kind == 19 && !MASS_FIXED ? fmi2OK : fmi2Error;
        expect(refusals[i].label, __LINE__, got, want, before);
        FreeInstance(r); /* also frees any FMU state it made */
        state = NULL;
    }

    /* Model Exchange: wrong sizes, NULL arrays, non-finite numbers, calls in the wrong
     * mode or of the other interface. */
    struct { const char *label; int kind; } me_refusals[] = {
        {"SetContinuousStates NULL", 0}, {"SetContinuousStates nx + 1", 1},
        {"SetContinuousStates NaN", 2}, {"GetDerivatives NULL", 3}, {"GetDerivatives nx + 1", 4},
        {"GetContinuousStates nx + 1", 5}, {"GetNominals NULL", 6}, {"GetEventIndicators ni = 1", 7},
        {"SetTime NaN", 8}, {"SetTime inf", 9}, {"CompletedIntegratorStep NULL", 10},
        {"NewDiscreteStates in continuous-time mode", 11}, {"DoStep on Model Exchange", 12},
        {"GetRealOutputDerivatives on Model Exchange", 13},
        {"SetRealInputDerivatives on Model Exchange", 14}, {"EnterContinuousTimeMode twice", 15},
        {"SetContinuousStates in event mode", 16}, {"NewDiscreteStates NULL", 17},
        {"SetContinuousStates +inf", 18},
    };
    for (size_t i = 0; HAS_ME && i < sizeof me_refusals / sizeof me_refusals[0]; i++) {
        fmi2Component r = ready_me();
        fmi2Real x[MAX_STATES + 1] = {0}, dx[MAX_STATES + 1];
        fmi2Boolean enter = fmi2False, stop = fmi2False;
        fmi2ValueReference one = VR_ZR, out = VR_ZS;
        fmi2Integer order1 = 1;
        fmi2Real value = 1.0;
        fmi2Status got = fmi2OK;
        int before = logged;
        switch (me_refusals[i].kind) {
        case 0: got = NX ? SetContinuousStates(r, NULL, NX) : SetContinuousStates(r, NULL, 1); break;
        case 1: got = SetContinuousStates(r, x, NX + 1); break;
        case 2: x[0] = NAN; got = SetContinuousStates(r, x, NX ? NX : 1); break;
        case 3: got = GetDerivatives(r, NULL, NX ? NX : 1); break;
        case 4: got = GetDerivatives(r, dx, NX + 1); break;
        case 5: got = GetContinuousStates(r, dx, NX + 1); break;
        case 6: got = GetNominalsOfContinuousStates(r, NULL, NX ? NX : 1); break;
        case 7: got = GetEventIndicators(r, dx, 1); break;
        case 8: got = SetTime(r, NAN); break;
        case 9: got = SetTime(r, INFINITY); break;
        case 10: got = CompletedIntegratorStep(r, fmi2True, NULL, &stop); break;
        case 11: got = NewDiscreteStates(r, &info); break;
        case 12: got = DoStep(r, 0.0, 0.1, fmi2True); break;
        case 13: got = GetRealOutputDerivatives(r, &out, 1, &order1, dx); break;
        case 14: got = SetRealInputDerivatives(r, &one, 1, &order1, &value); break;
        case 15: got = EnterContinuousTimeMode(r); break;
        case 16: EnterEventMode(r); got = SetContinuousStates(r, x, NX); break;
        case 17: EnterEventMode(r); got = NewDiscreteStates(r, NULL); break;
        case 18: x[0] = INFINITY; got = SetContinuousStates(r, x, NX ? NX : 1); break;
        }
        (void)enter;
        expect(me_refusals[i].label, __LINE__, got, fmi2Error, before);
        FreeInstance(r);
    }
    /* The Model Exchange cycle itself works and keeps its numbers finite. */
    if (HAS_ME) {
        fmi2Component m = ready_me();
        fmi2Real x[MAX_STATES], dx[MAX_STATES], nominal[MAX_STATES];
        fmi2Boolean enter = fmi2True, stop = fmi2True;
        EXPECT(GetContinuousStates(m, x, NX), fmi2OK);
        EXPECT(GetNominalsOfContinuousStates(m, nominal, NX), fmi2OK);
        EXPECT(GetEventIndicators(m, NULL, 0), fmi2OK);
        int all_ok = 1;
        for (int k = 0; k < 100; k++) {
            all_ok &= SetTime(m, 1e-3 * k) == fmi2OK;
            all_ok &= GetDerivatives(m, dx, NX) == fmi2OK;
            for (size_t j = 0; j < NX; j++) x[j] += 1e-3 * dx[j];
            all_ok &= SetContinuousStates(m, x, NX) == fmi2OK;
            all_ok &= CompletedIntegratorStep(m, fmi2True, &enter, &stop) == fmi2OK;
        }
        CHECK(all_ok && enter == fmi2False && stop == fmi2False);
        for (size_t j = 0; j < NX; j++) CHECK(isfinite(x[j]) && nominal[j] == 1.0);
        EXPECT(EnterEventMode(m), fmi2OK);
        EXPECT(NewDiscreteStates(m, &info), fmi2OK);
        CHECK(info.newDiscreteStatesNeeded == fmi2False && info.terminateSimulation == fmi2False);
        EXPECT(Terminate(m), fmi2OK);
        FreeInstance(m);
    }

    /* Non-physical parameters are refused when initialization ends. */
    {
        struct { fmi2ValueReference vr; double value; } bad_params[] = {
            {VR_MS, 0.0}, {VR_MS, -250.0}, {VR_ZERO_A, 0.0}, {VR_ZERO_B, 0.0}, {VR_BS, -1.0},
            {VR_KT, 0.0}, {VR_NEGATIVE, -2.0}};
        for (size_t i = 0; i < sizeof bad_params / sizeof bad_params[0]; i++) {
            fmi2Component p = make("params");
            SetupExperiment(p, fmi2False, 0, 0, fmi2False, 0);
            EXPECT(SetReal(p, &bad_params[i].vr, 1, &bad_params[i].value), fmi2OK);
            EXPECT(EnterInitializationMode(p), fmi2OK);
            EXPECT(ExitInitializationMode(p), fmi2Error);
            FreeInstance(p);
        }
    }

    /* Stiff parameters that pass a sign check: refused at initialization for a motion
       beyond any suspension, or stepped in bounded time; never a hang (the watchdog ends
       the program if a call does not return). */
    {
        double stiff[] = {1e15, 1e18, 1e20};
        for (size_t i = 0; i < sizeof stiff / sizeof stiff[0]; i++) {
            fmi2Component p = make("stiff");
            SetupExperiment(p, fmi2False, 0, 0, fmi2False, 0);
            EXPECT(SetReal(p, &VR_KT, 1, &stiff[i]), fmi2OK);
            EXPECT(EnterInitializationMode(p), fmi2OK);
            watchdog(300);
            int logs = logged;
            fmi2Status status = ExitInitializationMode(p);
            cases++;
            if (status == fmi2Error) {
                if (logged == logs || !strstr(last_message, "fastest motion")) {
                    failed++;
                    fprintf(stderr, "FAIL stiff %g refused without saying why: %s\n", stiff[i], last_message);
                }
            } else if (status == fmi2OK) {
                for (int k = 0; k < 20; k++) EXPECT(DoStep(p, k * 1e-3, 1e-3, fmi2True), fmi2OK);
            } else {
                failed++;
                fprintf(stderr, "FAIL stiff %g: ExitInitializationMode gave %d\n", stiff[i], (int)status);
            }
            watchdog(0);
            FreeInstance(p);
        }
    }

    /* Status getters, terminate twice, calls after terminate. */
    c = ready();
    EXPECT(GetStatus(c, fmi2DoStepStatus, &status_value), fmi2Discard);
    EXPECT(GetStatus(c, (fmi2StatusKind)99, &status_value), fmi2Discard);
    EXPECT(GetIntegerStatus(c, fmi2PendingStatus, &integer_status), fmi2Discard);
    EXPECT(GetStringStatus(c, fmi2PendingStatus, &string_status), fmi2Discard);
    EXPECT(GetBooleanStatus(c, fmi2Terminated, &boolean_status), fmi2OK);
    CHECK(boolean_status == fmi2False);
    EXPECT(DoStep(c, 0.0, 0.25, fmi2True), fmi2OK);
    EXPECT(GetRealStatus(c, fmi2LastSuccessfulTime, &real_status), fmi2OK);
    CHECK(real_status == 0.25);
    EXPECT(Terminate(c), fmi2OK);
    EXPECT(GetReal(c, vr, 1, real), fmi2OK);
    EXPECT(Terminate(c), fmi2Error);
    EXPECT(DoStep(c, 0.25, 0.25, fmi2True), fmi2Error);
    EXPECT(Reset(c), fmi2OK);
    FreeInstance(c);

    /* Reset and reuse gives the same results as a fresh instance. */
    {
        double fresh[MAX_OUT], reused[MAX_OUT];
        fmi2Component a = ready(), b = ready();
        CHECK(run(a, 300, 1e-3, 2, fresh));
        CHECK(run(b, 120, 1e-3, 5, reused));
        EXPECT(Reset(b), fmi2OK);
        SetupExperiment(b, fmi2False, 0.0, 0.0, fmi2True, 10.0);
        EnterInitializationMode(b);
        apply_setup(b); /* Reset went back to the defaults */
        ExitInitializationMode(b);
        CHECK(run(b, 300, 1e-3, 2, reused));
        CHECK(memcmp(fresh, reused, N_OUT * sizeof fresh[0]) == 0);
        FreeInstance(a);
        FreeInstance(b);
    }

    /* FMU state: garbage bytes are refused and the instance steps on; a state made by
       one instance is refused by another. */
    {
        fmi2Component a = ready(), b = ready();
        char garbage[64];
        memset(garbage, 0x5a, sizeof garbage);
        fmi2FMUstate s = NULL, other = NULL;
        EXPECT(DeSerializeFMUstate(a, garbage, sizeof garbage, &s), fmi2Error);
        EXPECT(DeSerializeFMUstate(a, NULL, 10, &s), fmi2Error);
        EXPECT(DoStep(a, 0.0, 0.1, fmi2True), fmi2OK);
        EXPECT(GetFMUstate(b, &other), fmi2OK);
        EXPECT(SetFMUstate(a, other), fmi2Error);
        EXPECT(DoStep(a, 0.1, 0.1, fmi2True), fmi2OK);
        EXPECT(FreeFMUstate(b, &other), fmi2OK);
        CHECK(other == NULL);
        EXPECT(FreeFMUstate(b, &other), fmi2OK); /* freeing NULL is a no-op */
        EXPECT(GetFMUstate(a, &s), fmi2OK);
        EXPECT(SerializedFMUstateSize(a, s, &size), fmi2OK);
        char *bytes = malloc(size);
        EXPECT(SerializeFMUstate(a, s, bytes, size), fmi2OK);
        fmi2FMUstate copy = NULL;
        EXPECT(DeSerializeFMUstate(b, bytes, size, &copy), fmi2OK);
        EXPECT(SetFMUstate(b, copy), fmi2OK);
        double ya[MAX_OUT], yb[MAX_OUT];
        fmi2ValueReference outs[MAX_OUT];
        output_refs(outs);
        for (int k = 2; k < 50; k++) {
            DoStep(a, k * 0.1, 0.1, fmi2True);
            DoStep(b, k * 0.1, 0.1, fmi2True);
        }
        GetReal(a, outs, N_OUT, ya);
        GetReal(b, outs, N_OUT, yb);
        CHECK(memcmp(ya, yb, N_OUT * sizeof ya[0]) == 0);
        free(bytes);
        FreeInstance(a); /* frees s */
        FreeInstance(b); /* frees copy */
    }
    printf("hostile: %d cases, %d passed, %d failed\n", cases, cases - failed, failed);
}

static void cycles(int n) {
    for (int i = 0; i < n; i++) {
        fmi2Component c = ready();
        double y[MAX_OUT];
        fmi2FMUstate s = NULL;
        size_t size = 0;
        if (!c || !run(c, 10, 1e-3, i % 4, y) || GetFMUstate(c, &s) != fmi2OK ||
            SerializedFMUstateSize(c, s, &size) != fmi2OK) {
            failed++;
            continue;
        }
        char *bytes = malloc(size);
        if (SerializeFMUstate(c, s, bytes, size) != fmi2OK) failed++;
        free(bytes);
        if (i % 2) FreeFMUstate(c, &s); /* the other half is left for FreeInstance */
        if (Terminate(c) != fmi2OK) failed++;
        FreeInstance(c);
        cases++;
    }
    printf("cycles: %d instantiate/free cycles, %d failed\n", cases, failed);
}

struct job {
    int variant;
    double y[MAX_OUT];
    int ok;
};

static void *drive_job(void *arg) {
    struct job *job = arg;
    fmi2Component c = ready();
    job->ok = c && run(c, 3000, 1e-3 * (1 + job->variant % 3), job->variant, job->y);
    if (c) FreeInstance(c);
    return NULL;
}

static void threads(int n) {
    struct job *parallel = calloc((size_t)n, sizeof *parallel);
    struct job *serial = calloc((size_t)n, sizeof *serial);
    pthread_t *ids = calloc((size_t)n, sizeof *ids);
    for (int i = 0; i < n; i++) {
        serial[i].variant = parallel[i].variant = i;
        drive_job(&serial[i]);
    }
    for (int i = 0; i < n; i++) pthread_create(&ids[i], NULL, drive_job, &parallel[i]);
    for (int i = 0; i < n; i++) pthread_join(ids[i], NULL);
    for (int i = 0; i < n; i++) {
        cases++;
        if (!parallel[i].ok || !serial[i].ok || memcmp(parallel[i].y, serial[i].y, sizeof serial[i].y) != 0) {
            failed++;
            fprintf(stderr, "FAIL: thread %d differs from the serial run\n", i);
        }
    }
    printf("threads: %d threads, %d bit-identical to the serial run, %d failed\n", n, cases - failed, failed);
    free(parallel);
    free(serial);
    free(ids);
}

static void instances(int n) {
    fmi2Component *all = calloc((size_t)n, sizeof *all);
    const fmi2ValueReference zr = VR_ZR;
    fmi2ValueReference out[MAX_OUT];
    output_refs(out);
    int live = 0;
    for (int i = 0; i < n; i++) {
        all[i] = ready();
        live += all[i] != NULL;
    }
    const int steps = 20;
    for (int k = 0; k < steps; k++) {
        for (int i = 0; i < n; i++) {
            double value = road(k, i % 7);
            if (SetReal(all[i], &zr, 1, &value) != fmi2OK || DoStep(all[i], k * 1e-3, 1e-3, fmi2True) != fmi2OK) failed++;
        }
    }
    /* Each instance equals a lone instance driven the same way. */
    for (int variant = 0; variant < 7 && variant < n; variant++) {
        double together[MAX_OUT], alone[MAX_OUT];
        fmi2Component solo = ready();
        cases++;
        if (GetReal(all[variant], out, N_OUT, together) != fmi2OK || !run(solo, steps, 1e-3, variant, alone) ||
            memcmp(together, alone, N_OUT * sizeof alone[0]) != 0) {
            failed++;
            fprintf(stderr, "FAIL: instance %d differs from a lone instance\n", variant);
        }
        FreeInstance(solo);
    }
    for (int i = 0; i < n; i++) FreeInstance(all[i]);
    free(all);
    printf("instances: %d live instances, %d steps each, %d failed\n", live, steps, failed);
    if (live != n) failed++;
}

int main(int argc, char **argv) {
    if (argc < 4) {
        fprintf(stderr, "usage: %s LIBRARY GUID hostile|cycles N|threads N|instances N\n", argv[0]);
        return 2;
    }
    void *library = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!library) {
        fprintf(stderr, "dlopen: %s\n", dlerror());
        return 2;
    }
    if (fmi2_resolve(library) != 0) return 2;
    guid = argv[2];
    const char *layout = getenv("ROBUSTNESS_LAYOUT");
    if (layout && !read_layout(layout)) return 2;
    const char *setup = getenv("ROBUSTNESS_SETUP");
    if (setup && !read_setup(setup)) return 2;
    int n = argc > 4 ? atoi(argv[4]) : 0;
    if (strcmp(argv[3], "hostile") == 0) hostile();
    else if (strcmp(argv[3], "cycles") == 0) cycles(n);
    else if (strcmp(argv[3], "threads") == 0) threads(n);
    else if (strcmp(argv[3], "instances") == 0) instances(n);
    else {
        fprintf(stderr, "unknown mode %s\n", argv[3]);
        return 2;
    }
    dlclose(library);
    return failed ? 1 : 0;
}
