/*
 * The FMI 2.0 logger callback of the aab master.
 *
 * fmi2CallbackLogger is C-variadic (the message is a printf format with its arguments), and
 * stable Rust cannot define a variadic function. This shim formats the message with vsnprintf
 * and hands the finished text to one non-variadic Rust function. The component environment the
 * FMU passes back is an `aab_fmi2_log_target` (declared identically in src/fmu/abi2.rs): the Rust
 * sink and the instance's log context, so that each instance's messages reach its own context.
 */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

typedef void (*aab_fmi2_sink)(void *context, int status, const char *category,
                              const char *message);

typedef struct {
    aab_fmi2_sink sink;
    void *context;
} aab_fmi2_log_target;

/* Messages up to this length are formatted on the stack; longer ones on the heap. */
#define AAB_FMI2_STACK_MESSAGE 1024

void aab_fmi2_logger(void *component_environment, const char *instance_name, int status,
                     const char *category, const char *message, ...) {
    const aab_fmi2_log_target *target = (const aab_fmi2_log_target *)component_environment;
    char stack[AAB_FMI2_STACK_MESSAGE];
    char *heap = NULL;
    const char *text = stack;
    va_list args, again;
    int n;
    (void)instance_name; /* the context knows the instance's name */
    if (target == NULL || target->sink == NULL) {
        return;
    }
    if (message == NULL) {
        target->sink(target->context, status, category, "");
        return;
    }
    va_start(args, message);
    va_copy(again, args);
    n = vsnprintf(stack, sizeof stack, message, args);
    if (n < 0) {
        /* An encoding error in the format: pass the format itself rather than nothing. */
        text = message;
    } else if ((size_t)n >= sizeof stack) {
        heap = (char *)malloc((size_t)n + 1);
        if (heap != NULL && vsnprintf(heap, (size_t)n + 1, message, again) >= 0) {
            text = heap;
        } /* else: the truncated stack copy */
    }
    va_end(again);
    va_end(args);
    target->sink(target->context, status, category, text);
    free(heap);
}
