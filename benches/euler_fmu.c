/* The comparison FMU of benches/fmi_cycle.rs: a quarter car's body alone on two states
 * (x, v), x'' = (-k x - c x' + k zr + F) / m, stepped by forward Euler, behind the FMI 2.0
 * Co-Simulation functions the benchmark calls. It is the kind of small C FMU that the FMI
 * reference models are: value references range-checked, a null instance refused, no
 * state machine, no logging. Built by the benchmark with the system's C compiler; its
 * types are spelled out so that it needs no header.
 *
 * Value references match the quarter car's cycle: 10 and 11 are the inputs (zr, F), 12 to
 * 21 the ten outputs (x, v, a, x - zr, the spring force, the damper force, the force on
 * the road, the energy, and x and v again). */

#include <stdlib.h>
#include <string.h>

typedef void *Component;
typedef unsigned int ValueReference;

enum { OK = 0, ERROR = 3 };
enum { INPUTS = 10, OUTPUTS = 12, VARIABLES = 22 };

typedef struct {
    double x, v, time;
    double m, k, c;
    double values[VARIABLES];
} Euler;

static void outputs(Euler *e) {
    double zr = e->values[INPUTS], force = e->values[INPUTS + 1];
    double spring = -e->k * (e->x - zr), damper = -e->c * e->v;
    double *y = e->values + OUTPUTS;
    y[0] = e->x;
    y[1] = e->v;
    y[2] = (spring + damper + force) / e->m;
    y[3] = e->x - zr;
    y[4] = spring;
    y[5] = damper;
    y[6] = -(spring + damper);
    y[7] = 0.5 * e->m * e->v * e->v + 0.5 * e->k * (e->x - zr) * (e->x - zr);
    y[8] = e->x;
    y[9] = e->v;
}

Component fmi2Instantiate(const char *name, int type, const char *guid, const char *location,
                          const void *callbacks, int visible, int logging) {
    (void)name; (void)type; (void)guid; (void)location; (void)callbacks; (void)visible;
    (void)logging;
    Euler *e = calloc(1, sizeof(Euler));
    if (e) {
        e->m = 250.0;
        e->k = 16000.0;
        e->c = 1500.0;
    }
    return e;
}

void fmi2FreeInstance(Component c) { free(c); }

int fmi2SetupExperiment(Component c, int tolerance_defined, double tolerance, double start,
                        int stop_defined, double stop) {
    (void)tolerance_defined; (void)tolerance; (void)stop_defined; (void)stop;
    if (!c) return ERROR;
    ((Euler *)c)->time = start;
    return OK;
}

int fmi2EnterInitializationMode(Component c) { return c ? OK : ERROR; }

int fmi2ExitInitializationMode(Component c) {
    if (!c) return ERROR;
    outputs((Euler *)c);
    return OK;
}

int fmi2SetReal(Component c, const ValueReference vr[], size_t n, const double value[]) {
    Euler *e = c;
    if (!e || (n && (!vr || !value))) return ERROR;
    for (size_t i = 0; i < n; i++) {
        if (vr[i] < INPUTS || vr[i] >= OUTPUTS) return ERROR;
        e->values[vr[i]] = value[i];
    }
    return OK;
}

int fmi2GetReal(Component c, const ValueReference vr[], size_t n, double value[]) {
    Euler *e = c;
    if (!e || (n && (!vr || !value))) return ERROR;
    for (size_t i = 0; i < n; i++) {
        if (vr[i] >= VARIABLES) return ERROR;
        value[i] = e->values[vr[i]];
    }
    return OK;
}

int fmi2DoStep(Component c, double t, double h, int no_prior) {
    (void)no_prior;
    Euler *e = c;
    if (!e || !(h > 0.0)) return ERROR;
    double a = e->values[OUTPUTS + 2];
    e->x += h * e->v;
    e->v += h * a;
    e->time = t + h;
    outputs(e);
    return OK;
}

/* Unused by the cycle; present so that the library resolves like the others. */
int fmi2SetRealInputDerivatives(Component c, const ValueReference vr[], size_t n,
                                const int order[], const double value[]) {
    (void)c; (void)vr; (void)n; (void)order; (void)value;
    return ERROR;
}

int fmi2SetBoolean(Component c, const ValueReference vr[], size_t n, const int value[]) {
    (void)c; (void)vr; (void)n; (void)value;
    return ERROR;
}
