/* A small FMI 3.0 Co-Simulation FMU written from scratch for the master's tests:
 * a mass-spring-damper m x'' = F - k x - c v, integrated with semi-implicit Euler on
 * internal steps of at most 1e-4 s. Discards a communication step longer than maxStep
 * (when maxStep > 0) that starts at or after discardAfter, checks its instantiationToken, supports FMU state. */
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef void *fmi3Instance;
typedef void *fmi3InstanceEnvironment;
typedef void *fmi3FMUState;
typedef unsigned int fmi3ValueReference;
typedef double fmi3Float64;
typedef int fmi3Int32;
typedef long long fmi3Int64;
typedef bool fmi3Boolean;
typedef const char *fmi3String;
typedef enum { fmi3OK, fmi3Warning, fmi3Discard, fmi3Error, fmi3Fatal } fmi3Status;
typedef void (*fmi3LogMessageCallback)(fmi3InstanceEnvironment, fmi3Status, fmi3String, fmi3String);

#ifndef TOKEN
#define TOKEN "{aab-test-oscillator-1}"
#endif
#define EXPORT __attribute__((visibility("default")))

typedef struct {
    double m, k, c, x0, v0, max_step, F, x, v, time, spring, discard_after;
    int steps;
    bool flag;
    char label[64];
} State;

typedef struct {
    State s;
    fmi3InstanceEnvironment env;
    fmi3LogMessageCallback log;
    char name[128];
    bool logging;
} Osc;

static void logf_(Osc *o, fmi3Status st, const char *msg) {
    if (o->log) o->log(o->env, st, st >= fmi3Error ? "logStatusError" : "logEvents", msg);
}

EXPORT const char *fmi3GetVersion(void) { return "3.0"; }
EXPORT fmi3Status fmi3SetDebugLogging(fmi3Instance i, fmi3Boolean on, size_t n, const fmi3String c[]) {
    ((Osc *)i)->logging = on; return fmi3OK;
}

EXPORT fmi3Instance fmi3InstantiateCoSimulation(fmi3String name, fmi3String token, fmi3String res,
    fmi3Boolean visible, fmi3Boolean loggingOn, fmi3Boolean eventModeUsed, fmi3Boolean early,
    const fmi3ValueReference req[], size_t nreq, fmi3InstanceEnvironment env,
    fmi3LogMessageCallback log, void *intermediate) {
    if (!token || strcmp(token, TOKEN) != 0) {
        if (log) log(env, fmi3Error, "logStatusError", "instantiationToken mismatch: the modelDescription does not belong to this binary");
        return NULL;
    }
    Osc *o = calloc(1, sizeof(Osc));
    o->env = env; o->log = log; o->logging = loggingOn;
    snprintf(o->name, sizeof o->name, "%s", name);
    o->s.m = 1; o->s.k = 100; o->s.c = 0; o->s.x0 = 0; o->s.v0 = 0; o->s.max_step = 0; o->s.discard_after = 0;
    snprintf(o->s.label, sizeof o->s.label, "osc");
    if (loggingOn) logf_(o, fmi3OK, "instantiated");
    return o;
}
EXPORT void fmi3FreeInstance(fmi3Instance i) { free(i); }
EXPORT fmi3Status fmi3EnterInitializationMode(fmi3Instance i, fmi3Boolean tolDef, fmi3Float64 tol,
    fmi3Float64 start, fmi3Boolean stopDef, fmi3Float64 stop) {
    Osc *o = i; o->s.time = start; o->s.x = o->s.x0; o->s.v = o->s.v0; return fmi3OK;
}
EXPORT fmi3Status fmi3ExitInitializationMode(fmi3Instance i) { return fmi3OK; }
EXPORT fmi3Status fmi3Terminate(fmi3Instance i) { return fmi3OK; }
EXPORT fmi3Status fmi3Reset(fmi3Instance i) { return fmi3OK; }

/* value references: 1 m, 2 k, 3 c, 4 x0, 5 v0, 6 maxStep, 7 F (input), 8 x, 9 v (outputs),
 * 13 springForce = k x (output), 14 discardAfter, 0 time, 10 steps (Int32 output), 11 flag (Boolean parameter), 12 label (String parameter) */
static double *fref(Osc *o, fmi3ValueReference vr) {
    switch (vr) {
    case 0: return &o->s.time; case 1: return &o->s.m; case 2: return &o->s.k; case 3: return &o->s.c;
    case 4: return &o->s.x0; case 5: return &o->s.v0; case 6: return &o->s.max_step;
    case 7: return &o->s.F; case 8: return &o->s.x; case 9: return &o->s.v;
    case 13: o->s.spring = o->s.k * o->s.x; return &o->s.spring;
    case 14: return &o->s.discard_after;
    default: return NULL;
    }
}
EXPORT fmi3Status fmi3GetFloat64(fmi3Instance i, const fmi3ValueReference vr[], size_t n, fmi3Float64 v[], size_t nv) {
    for (size_t j = 0; j < n; j++) { double *p = fref(i, vr[j]); if (!p) return fmi3Error; v[j] = *p; }
    return fmi3OK;
}
EXPORT fmi3Status fmi3SetFloat64(fmi3Instance i, const fmi3ValueReference vr[], size_t n, const fmi3Float64 v[], size_t nv) {
    for (size_t j = 0; j < n; j++) { double *p = fref(i, vr[j]); if (!p || vr[j] == 0 || (vr[j] >= 8 && vr[j] != 14)) return fmi3Error; *p = v[j]; }
    return fmi3OK;
}
EXPORT fmi3Status fmi3GetInt32(fmi3Instance i, const fmi3ValueReference vr[], size_t n, fmi3Int32 v[], size_t nv) {
    for (size_t j = 0; j < n; j++) { if (vr[j] != 10) return fmi3Error; v[j] = ((Osc *)i)->s.steps; }
    return fmi3OK;
}
EXPORT fmi3Status fmi3SetInt32(fmi3Instance i, const fmi3ValueReference vr[], size_t n, const fmi3Int32 v[], size_t nv) { return fmi3Error; }
EXPORT fmi3Status fmi3GetBoolean(fmi3Instance i, const fmi3ValueReference vr[], size_t n, fmi3Boolean v[], size_t nv) {
    for (size_t j = 0; j < n; j++) { if (vr[j] != 11) return fmi3Error; v[j] = ((Osc *)i)->s.flag; }
    return fmi3OK;
}
EXPORT fmi3Status fmi3SetBoolean(fmi3Instance i, const fmi3ValueReference vr[], size_t n, const fmi3Boolean v[], size_t nv) {
    for (size_t j = 0; j < n; j++) { if (vr[j] != 11) return fmi3Error; ((Osc *)i)->s.flag = v[j]; }
    return fmi3OK;
}
EXPORT fmi3Status fmi3GetString(fmi3Instance i, const fmi3ValueReference vr[], size_t n, fmi3String v[], size_t nv) {
    for (size_t j = 0; j < n; j++) { if (vr[j] != 12) return fmi3Error; v[j] = ((Osc *)i)->s.label; }
    return fmi3OK;
}
EXPORT fmi3Status fmi3SetString(fmi3Instance i, const fmi3ValueReference vr[], size_t n, const fmi3String v[], size_t nv) {
    for (size_t j = 0; j < n; j++) { if (vr[j] != 12) return fmi3Error; snprintf(((Osc *)i)->s.label, 64, "%s", v[j]); }
    return fmi3OK;
}
#ifndef OMIT_DOSTEP
EXPORT fmi3Status fmi3DoStep(fmi3Instance i, fmi3Float64 t, fmi3Float64 h, fmi3Boolean noSetPrior,
    fmi3Boolean *event, fmi3Boolean *terminate, fmi3Boolean *early, fmi3Float64 *last) {
    Osc *o = i; State *s = &o->s;
    *event = false; *terminate = false; *early = false; *last = t;
    if (s->max_step > 0 && h > s->max_step * (1 + 1e-12) && t >= s->discard_after - 1e-12) {
        logf_(o, fmi3Discard, "step too long: discarded");
        return fmi3Discard;
    }
    int n = (int)ceil(h / 1e-4 - 1e-9); if (n < 1) n = 1;
    double dt = h / n;
    for (int j = 0; j < n; j++) {
        s->v += dt * (s->F - s->k * s->x - s->c * s->v) / s->m;
        s->x += dt * s->v;
    }
    s->time = t + h; s->steps++; *last = s->time;
    return fmi3OK;
}
#endif
EXPORT fmi3Status fmi3GetFMUState(fmi3Instance i, fmi3FMUState *st) {
    if (!*st) *st = malloc(sizeof(State));
    memcpy(*st, &((Osc *)i)->s, sizeof(State));
    return fmi3OK;
}
EXPORT fmi3Status fmi3SetFMUState(fmi3Instance i, fmi3FMUState st) {
    memcpy(&((Osc *)i)->s, st, sizeof(State)); return fmi3OK;
}
EXPORT fmi3Status fmi3FreeFMUState(fmi3Instance i, fmi3FMUState *st) { free(*st); *st = NULL; return fmi3OK; }

/* Functions of other interfaces and types this model does not use: present (importers such
 * as fmpy resolve every FMI 3.0 function) but refusing. */
#define STUB(n) EXPORT int n(void) { return fmi3Error; }
EXPORT void *fmi3InstantiateModelExchange(void) { return NULL; }
EXPORT void *fmi3InstantiateScheduledExecution(void) { return NULL; }
STUB(fmi3EnterEventMode) STUB(fmi3GetFloat32) STUB(fmi3SetFloat32) STUB(fmi3GetInt8) STUB(fmi3SetInt8)
STUB(fmi3GetUInt8) STUB(fmi3SetUInt8) STUB(fmi3GetInt16) STUB(fmi3SetInt16) STUB(fmi3GetUInt16)
STUB(fmi3SetUInt16) STUB(fmi3GetUInt32) STUB(fmi3SetUInt32) STUB(fmi3GetInt64) STUB(fmi3SetInt64)
STUB(fmi3GetUInt64) STUB(fmi3SetUInt64) STUB(fmi3GetBinary) STUB(fmi3SetBinary) STUB(fmi3GetClock)
STUB(fmi3SetClock) STUB(fmi3GetNumberOfVariableDependencies) STUB(fmi3GetVariableDependencies)
STUB(fmi3SerializedFMUStateSize) STUB(fmi3SerializeFMUState) STUB(fmi3DeserializeFMUState)
STUB(fmi3GetDirectionalDerivative) STUB(fmi3GetAdjointDerivative) STUB(fmi3EnterConfigurationMode)
STUB(fmi3ExitConfigurationMode) STUB(fmi3GetIntervalDecimal) STUB(fmi3GetIntervalFraction)
STUB(fmi3GetShiftDecimal) STUB(fmi3GetShiftFraction) STUB(fmi3SetIntervalDecimal)
STUB(fmi3SetIntervalFraction) STUB(fmi3SetShiftDecimal) STUB(fmi3SetShiftFraction)
STUB(fmi3EvaluateDiscreteStates) STUB(fmi3UpdateDiscreteStates) STUB(fmi3EnterContinuousTimeMode)
STUB(fmi3CompletedIntegratorStep) STUB(fmi3SetTime) STUB(fmi3SetContinuousStates)
STUB(fmi3GetContinuousStateDerivatives) STUB(fmi3GetEventIndicators) STUB(fmi3GetContinuousStates)
STUB(fmi3GetNominalsOfContinuousStates) STUB(fmi3GetNumberOfEventIndicators)
STUB(fmi3GetNumberOfContinuousStates) STUB(fmi3EnterStepMode) STUB(fmi3GetOutputDerivatives)
STUB(fmi3ActivateModelPartition)
