/* The FMI 2.0 logger callback of the seedsim host (fmi2CallbackLogger, FMI 2.0.5 §2.1.5).
 *
 * The callback is variadic (printf-style), which stable Rust cannot define, so these few lines
 * format the message with vsnprintf and forward the finished text to a non-variadic Rust
 * function. `env` (the componentEnvironment given at fmi2Instantiate) points to a
 * `seedsim_logger_env`: the Rust function and its context. */

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

typedef void (*seedsim_log_sink)(void *ctx, const char *instance, int status, const char *category, const char *text);

typedef struct {
    seedsim_log_sink sink;
    void *ctx;
} seedsim_logger_env;

void seedsim_fmi2_logger(void *env, const char *instance, int status, const char *category, const char *message, ...) {
    seedsim_logger_env *e = (seedsim_logger_env *)env;
    char small[1024];
    char *text = small;
    va_list ap;
    int n;

    if (e == NULL || e->sink == NULL) {
        return;
    }
    if (message == NULL) {
        e->sink(e->ctx, instance, status, category, "");
        return;
    }
    va_start(ap, message);
    n = vsnprintf(small, sizeof small, message, ap);
    va_end(ap);
    if (n < 0) {
        /* A broken format: pass the format string itself rather than nothing. */
        e->sink(e->ctx, instance, status, category, message);
        return;
    }
    if ((size_t)n >= sizeof small) {
        char *big = (char *)malloc((size_t)n + 1);
        if (big != NULL) {
            va_start(ap, message);
            vsnprintf(big, (size_t)n + 1, message, ap);
            va_end(ap);
            text = big;
        }
    }
    e->sink(e->ctx, instance, status, category, text);
    if (text != small) {
        free(text);
    }
}
