/* Memory-check driver: dlopens a packed FMU binary as an importer would and runs the whole
 * life cycle CYCLES times: instantiate, initialise, step, FMU state get/set/serialise/
 * deserialise/free, refused calls (their log messages), reset, terminate, free. Every
 * cycle is driven the same way, so its outputs must equal the first cycle's bit for bit.
 * Run under valgrind memcheck or built with -fsanitize=address (scripts/harden.sh).
 *
 * usage: memcheck LIB.so TOKEN CYCLES IN_VRS OUT_VRS   (VRS: comma-separated)
 * MEMCHECK_DLCLOSE=1 also unloads the library at the end. */
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi3Functions.h"

#define LOAD(name)                                                                 \
    name##TYPE *name = (name##TYPE *)dlsym(lib, #name);                            \
    if (!name) {                                                                   \
        fprintf(stderr, "missing symbol %s\n", #name);                             \
        return 2;                                                                  \
    }

static size_t messages;

static void logger(fmi3InstanceEnvironment env, fmi3Status status, fmi3String category,
                   fmi3String message) {
    (void)status;
    if (env != (fmi3InstanceEnvironment)&messages) abort();
    messages += (strlen(category) + strlen(message)) > 0;
}

static size_t parse_vrs(const char *s, fmi3ValueReference *out, size_t cap) {
    size_t n = 0;
    while (*s && n < cap) {
        char *end;
        out[n++] = (fmi3ValueReference)strtoul(s, &end, 10);
        s = *end == ',' ? end + 1 : end;
        if (end == s && *s == 0) break;
    }
    return n;
}

#define CHECK(call)                                                                \
    do {                                                                           \
        fmi3Status st_ = (call);                                                   \
        if (st_ != fmi3OK) {                                                       \
            fprintf(stderr, "cycle %d: %s -> %d\n", cycle, #call, (int)st_);       \
            return 1;                                                              \
        }                                                                          \
    } while (0)

int main(int argc, char **argv) {
    if (argc != 6) {
        fprintf(stderr, "usage: %s LIB.so TOKEN CYCLES IN_VRS OUT_VRS\n", argv[0]);
        return 2;
    }
    void *lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
        fprintf(stderr, "dlopen: %s\n", dlerror());
        return 2;
    }
    const char *token = argv[2];
    int cycles = atoi(argv[3]);
    fmi3ValueReference in[64], out[64];
    size_t n_in = parse_vrs(argv[4], in, 64), n_out = parse_vrs(argv[5], out, 64);
    LOAD(fmi3InstantiateCoSimulation) LOAD(fmi3FreeInstance) LOAD(fmi3SetDebugLogging)
    LOAD(fmi3EnterInitializationMode) LOAD(fmi3ExitInitializationMode) LOAD(fmi3Terminate)
    LOAD(fmi3Reset) LOAD(fmi3SetFloat64) LOAD(fmi3GetFloat64) LOAD(fmi3DoStep)
    LOAD(fmi3GetFMUState) LOAD(fmi3SetFMUState) LOAD(fmi3FreeFMUState)
    LOAD(fmi3SerializedFMUStateSize) LOAD(fmi3SerializeFMUState) LOAD(fmi3DeserializeFMUState)
    LOAD(fmi3GetString)

    double first[64], y[64], u[64];
    for (int cycle = 0; cycle < cycles; cycle++) {
        fmi3Instance inst = fmi3InstantiateCoSimulation(
            "memcheck", token, NULL, fmi3False, cycle % 2 == 0, fmi3False, fmi3False, NULL, 0,
            &messages, logger, NULL);
        if (!inst) {
            fprintf(stderr, "cycle %d: instantiation failed\n", cycle);
            return 1;
        }
        if (cycle % 3 == 0) CHECK(fmi3SetDebugLogging(inst, fmi3True, 0, NULL));
        CHECK(fmi3EnterInitializationMode(inst, fmi3False, 0.0, 0.0, fmi3False, 0.0));
        for (size_t j = 0; j < n_in; j++) u[j] = 0.0;
        CHECK(fmi3SetFloat64(inst, in, n_in, u, n_in));
        CHECK(fmi3ExitInitializationMode(inst));
        double t = 0.0, h = 1e-5, last;
        fmi3Boolean a, b, c;
        for (int k = 0; k < 6; k++) {
            for (size_t j = 0; j < n_in; j++) u[j] = 1e-6 * (double)((k + 1) * (int)(j + 1));
            CHECK(fmi3SetFloat64(inst, in, n_in, u, n_in));
            CHECK(fmi3DoStep(inst, t, h, fmi3False, &a, &b, &c, &last));
            t += h;
        }
        /* FMU state: get, step on, restore; serialise, deserialise into a new one, restore. */
        fmi3FMUState s = NULL, s2 = NULL, kept = NULL;
        CHECK(fmi3GetFMUState(inst, &s));
        CHECK(fmi3DoStep(inst, t, h, fmi3False, &a, &b, &c, &last));
        CHECK(fmi3SetFMUState(inst, s));
        size_t size = 0;
        CHECK(fmi3SerializedFMUStateSize(inst, s, &size));
        fmi3Byte *buf = malloc(size);
        CHECK(fmi3SerializeFMUState(inst, s, buf, size));
        CHECK(fmi3DeserializeFMUState(inst, buf, size, &s2));
        CHECK(fmi3SetFMUState(inst, s2));
        /* Refused calls: a damaged buffer, a step of -1, an unknown value reference. */
        buf[0] ^= 0xff;
        if (fmi3DeserializeFMUState(inst, buf, size, &kept) != fmi3Error) return 1;
        if (fmi3DeserializeFMUState(inst, buf, size / 2, &kept) != fmi3Error) return 1;
        free(buf);
        if (fmi3DoStep(inst, t, -1.0, fmi3False, &a, &b, &c, &last) != fmi3Error) return 1;
        fmi3ValueReference bad = 999999;
        double v;
        if (fmi3GetFloat64(inst, &bad, 1, &v, 1) != fmi3Error) return 1;
        fmi3String str;
        if (fmi3GetString(inst, &bad, 1, &str, 1) != fmi3Error) return 1;
        CHECK(fmi3FreeFMUState(inst, &s2));
        if (cycle % 10 == 0) {
            CHECK(fmi3GetFMUState(inst, &kept)); /* left for fmi3FreeInstance to free */
        }
        CHECK(fmi3FreeFMUState(inst, &s));
        CHECK(fmi3DoStep(inst, t, h, fmi3False, &a, &b, &c, &last));
        CHECK(fmi3GetFloat64(inst, out, n_out, y, n_out));
        for (size_t j = 0; j < n_out; j++) {
            if (cycle == 0) {
                first[j] = y[j];
            } else if (memcmp(&first[j], &y[j], sizeof(double)) != 0) {
                fprintf(stderr, "cycle %d: output %zu differs from cycle 0\n", cycle, j);
                return 1;
            }
        }
        if (cycle % 7 == 0) CHECK(fmi3Reset(inst));
        else CHECK(fmi3Terminate(inst));
        fmi3FreeInstance(inst);
    }
    /* The FMU builds its variable table once per load and keeps it for the life of the
     * library (docs/hardening.md): after dlclose that is 15 kB a leak checker reports as
     * lost, once per load, not per instance. Unload only when asked. */
    if (getenv("MEMCHECK_DLCLOSE")) dlclose(lib);
    printf("%d cycles, %zu log messages, %zu outputs checked\n", cycles, messages, n_out);
    return 0;
}
