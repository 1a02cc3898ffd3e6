/* The oscillator of osc.c as an FMI 2.0 Co-Simulation FMU, written from scratch for the
 * master's FMI 2.0 tests: the same model, value references and arithmetic (m x'' = F - k x - c v,
 * semi-implicit Euler on internal steps of at most 1e-4 s), so that it gives osc.c's numbers
 * bit for bit. Discards (without terminating) a communication step longer than maxStep (when
 * maxStep > 0) that starts at or after discardAfter, logging a printf-formatted message through
 * the variadic FMI 2.0 logger; checks its guid; supports FMU state. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef void *fmi2Component;
typedef void *fmi2ComponentEnvironment;
typedef void *fmi2FMUstate;
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Integer;
typedef int fmi2Boolean;
typedef const char *fmi2String;
typedef enum { fmi2OK, fmi2Warning, fmi2Discard, fmi2Error, fmi2Fatal, fmi2Pending } fmi2Status;
typedef enum { fmi2ModelExchange, fmi2CoSimulation } fmi2Type;
typedef enum { fmi2DoStepStatus, fmi2PendingStatus, fmi2LastSuccessfulTime, fmi2Terminated } fmi2StatusKind;
typedef struct {
    void (*logger)(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...);
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void (*stepFinished)(fmi2ComponentEnvironment, fmi2Status);
    fmi2ComponentEnvironment componentEnvironment;
} fmi2CallbackFunctions;

#ifndef GUID
#define GUID "{aab-test-oscillator-1}"
#endif
#define EXPORT __attribute__((visibility("default")))

typedef struct {
    double m, k, c, x0, v0, max_step, F, x, v, time, spring, discard_after;
    int steps;
    int flag;
    char label[64];
} State;

typedef struct {
    State s;
    const fmi2CallbackFunctions *cb;
    char name[128];
} Osc;

EXPORT const char *fmi2GetTypesPlatform(void) { return "default"; }
EXPORT const char *fmi2GetVersion(void) { return "2.0"; }
EXPORT fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean on, size_t n, const fmi2String cat[]) { return fmi2OK; }

EXPORT fmi2Component fmi2Instantiate(fmi2String name, fmi2Type type, fmi2String guid, fmi2String res,
    const fmi2CallbackFunctions *cb, fmi2Boolean visible, fmi2Boolean loggingOn) {
    if (!cb || !cb->logger || !cb->allocateMemory || !cb->freeMemory) return NULL;
    if (type != fmi2CoSimulation) {
        cb->logger(cb->componentEnvironment, name, fmi2Error, "logStatusError", "fmuType %d: only Co-Simulation", (int)type);
        return NULL;
    }
    if (!guid || strcmp(guid, GUID) != 0) {
        cb->logger(cb->componentEnvironment, name, fmi2Error, "logStatusError",
                   "guid mismatch: got %s, this binary is %s", guid ? guid : "(null)", GUID);
        return NULL;
    }
    if (!res || strncmp(res, "file:///", 8) != 0) {
        cb->logger(cb->componentEnvironment, name, fmi2Error, "logStatusError", "resource location %s is not a file URI", res ? res : "(null)");
        return NULL;
    }
    Osc *o = cb->allocateMemory(1, sizeof(Osc));
    o->cb = cb;
    snprintf(o->name, sizeof o->name, "%s", name);
    o->s.m = 1; o->s.k = 100;
    snprintf(o->s.label, sizeof o->s.label, "osc");
    if (loggingOn) cb->logger(cb->componentEnvironment, name, fmi2OK, "logEvents", "instantiated as %s", name);
    return o;
}
EXPORT void fmi2FreeInstance(fmi2Component c) { Osc *o = c; if (o) o->cb->freeMemory(o); }
EXPORT fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean tolDef, fmi2Real tol, fmi2Real start, fmi2Boolean stopDef, fmi2Real stop) {
    ((Osc *)c)->s.time = start; return fmi2OK;
}
EXPORT fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
    Osc *o = c; o->s.x = o->s.x0; o->s.v = o->s.v0; return fmi2OK;
}
EXPORT fmi2Status fmi2ExitInitializationMode(fmi2Component c) { return fmi2OK; }
EXPORT fmi2Status fmi2Terminate(fmi2Component c) { return fmi2OK; }
EXPORT fmi2Status fmi2Reset(fmi2Component c) { return fmi2OK; }

/* Real value references as osc.c: 0 time, 1 m, 2 k, 3 c, 4 x0, 5 v0, 6 maxStep, 7 F (input),
 * 8 x, 9 v, 13 springForce (outputs), 14 discardAfter; Integer 10 steps; Boolean 11 flag;
 * String 12 label. */
static double *fref(Osc *o, fmi2ValueReference vr) {
    switch (vr) {
    case 0: return &o->s.time; case 1: return &o->s.m; case 2: return &o->s.k; case 3: return &o->s.c;
    case 4: return &o->s.x0; case 5: return &o->s.v0; case 6: return &o->s.max_step;
    case 7: return &o->s.F; case 8: return &o->s.x; case 9: return &o->s.v;
    case 13: o->s.spring = o->s.k * o->s.x; return &o->s.spring;
    case 14: return &o->s.discard_after;
    default: return NULL;
    }
}
EXPORT fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Real v[]) {
    for (size_t j = 0; j < n; j++) { double *p = fref(c, vr[j]); if (!p) return fmi2Error; v[j] = *p; }
    return fmi2OK;
}
EXPORT fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Real v[]) {
    for (size_t j = 0; j < n; j++) { double *p = fref(c, vr[j]); if (!p || vr[j] == 0 || (vr[j] >= 8 && vr[j] != 14)) return fmi2Error; *p = v[j]; }
    return fmi2OK;
}
EXPORT fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Integer v[]) {
    for (size_t j = 0; j < n; j++) { if (vr[j] != 10) return fmi2Error; v[j] = ((Osc *)c)->s.steps; }
    return fmi2OK;
}
EXPORT fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Integer v[]) { return n ? fmi2Error : fmi2OK; }
EXPORT fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Boolean v[]) {
    for (size_t j = 0; j < n; j++) { if (vr[j] != 11) return fmi2Error; v[j] = ((Osc *)c)->s.flag; }
    return fmi2OK;
}
EXPORT fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Boolean v[]) {
    for (size_t j = 0; j < n; j++) { if (vr[j] != 11) return fmi2Error; ((Osc *)c)->s.flag = v[j] != 0; }
    return fmi2OK;
}
EXPORT fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2String v[]) {
    for (size_t j = 0; j < n; j++) { if (vr[j] != 12) return fmi2Error; v[j] = ((Osc *)c)->s.label; }
    return fmi2OK;
}
EXPORT fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2String v[]) {
    for (size_t j = 0; j < n; j++) { if (vr[j] != 12) return fmi2Error; snprintf(((Osc *)c)->s.label, 64, "%s", v[j]); }
    return fmi2OK;
}
#ifndef OMIT_DOSTEP
EXPORT fmi2Status fmi2DoStep(fmi2Component c, fmi2Real t, fmi2Real h, fmi2Boolean noSetPrior) {
    Osc *o = c; State *s = &o->s;
    if (s->max_step > 0 && h > s->max_step * (1 + 1e-12) && t >= s->discard_after - 1e-12) {
        o->cb->logger(o->cb->componentEnvironment, o->name, fmi2Discard, "logStatusDiscard",
                      "step of %.3g s at t = %.3g s is longer than maxStep = %.3g s: discarded", h, t, s->max_step);
        return fmi2Discard;
    }
    int n = (int)ceil(h / 1e-4 - 1e-9); if (n < 1) n = 1;
    double dt = h / n;
    for (int j = 0; j < n; j++) {
        s->v += dt * (s->F - s->k * s->x - s->c * s->v) / s->m;
        s->x += dt * s->v;
    }
    s->time = t + h; s->steps++;
    return fmi2OK;
}
#endif
EXPORT fmi2Status fmi2CancelStep(fmi2Component c) { return fmi2Error; }
EXPORT fmi2Status fmi2GetStatus(fmi2Component c, fmi2StatusKind k, fmi2Status *v) { return fmi2Discard; }
EXPORT fmi2Status fmi2GetRealStatus(fmi2Component c, fmi2StatusKind k, fmi2Real *v) {
    if (k != fmi2LastSuccessfulTime) return fmi2Discard;
    *v = ((Osc *)c)->s.time; return fmi2OK;
}
EXPORT fmi2Status fmi2GetIntegerStatus(fmi2Component c, fmi2StatusKind k, fmi2Integer *v) { return fmi2Discard; }
EXPORT fmi2Status fmi2GetBooleanStatus(fmi2Component c, fmi2StatusKind k, fmi2Boolean *v) {
    if (k != fmi2Terminated) return fmi2Discard;
    *v = 0; return fmi2OK;
}
EXPORT fmi2Status fmi2GetStringStatus(fmi2Component c, fmi2StatusKind k, fmi2String *v) { return fmi2Discard; }
EXPORT fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *st) {
    Osc *o = c;
    if (!*st) *st = o->cb->allocateMemory(1, sizeof(State));
    memcpy(*st, &o->s, sizeof(State));
    return fmi2OK;
}
EXPORT fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate st) {
    memcpy(&((Osc *)c)->s, st, sizeof(State)); return fmi2OK;
}
EXPORT fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *st) { ((Osc *)c)->cb->freeMemory(*st); *st = NULL; return fmi2OK; }

/* Functions this model does not use: present (fmpy resolves every FMI 2.0 function) but
 * refusing. */
#define STUB(n) EXPORT int n(void) { return fmi2Error; }
STUB(fmi2SerializedFMUstateSize) STUB(fmi2SerializeFMUstate) STUB(fmi2DeSerializeFMUstate)
STUB(fmi2GetDirectionalDerivative) STUB(fmi2SetRealInputDerivatives) STUB(fmi2GetRealOutputDerivatives)
