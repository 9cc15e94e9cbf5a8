/* A stub FMI 2.0 co-simulation binary for the host's importer tests: it exports the 34
 * functions (fmi2CancelStep left out with -DOMIT_CANCEL_STEP), and fmi2Instantiate logs a
 * printf-style error through the master's logger and returns NULL. */

#include <stddef.h>

typedef void *C;
typedef void (*logger_t)(void *env, const char *instance, int status, const char *category, const char *message, ...);
typedef struct {
    logger_t logger;
    void *allocate;
    void *free;
    void *step_finished;
    void *env;
} callbacks_t;

#define ERR 3
#define F(name, ...) int name(__VA_ARGS__) { return ERR; }

const char *fmi2GetTypesPlatform(void) { return "default"; }
const char *fmi2GetVersion(void) { return "2.0"; }
F(fmi2SetDebugLogging, C c, int on, size_t n, const char *const *cats)
C fmi2Instantiate(const char *name, int type, const char *guid, const char *location, const callbacks_t *f, int visible, int logging) {
    (void)type; (void)guid; (void)visible; (void)logging;
    if (f != NULL && f->logger != NULL) {
        f->logger(f->env, name, ERR, "logStatusError", "cannot instantiate '%s' from %s: license %d missing", name, location, 42);
    }
    return NULL;
}
void fmi2FreeInstance(C c) { (void)c; }
F(fmi2SetupExperiment, C c, int a, double b, double d, int e, double g)
F(fmi2EnterInitializationMode, C c)
F(fmi2ExitInitializationMode, C c)
F(fmi2Terminate, C c)
F(fmi2Reset, C c)
F(fmi2GetReal, C c, const unsigned *vr, size_t n, double *v)
F(fmi2GetInteger, C c, const unsigned *vr, size_t n, int *v)
F(fmi2GetBoolean, C c, const unsigned *vr, size_t n, int *v)
F(fmi2GetString, C c, const unsigned *vr, size_t n, const char **v)
F(fmi2SetReal, C c, const unsigned *vr, size_t n, const double *v)
F(fmi2SetInteger, C c, const unsigned *vr, size_t n, const int *v)
F(fmi2SetBoolean, C c, const unsigned *vr, size_t n, const int *v)
F(fmi2SetString, C c, const unsigned *vr, size_t n, const char *const *v)
F(fmi2GetFMUstate, C c, C *s)
F(fmi2SetFMUstate, C c, C s)
F(fmi2FreeFMUstate, C c, C *s)
F(fmi2SerializedFMUstateSize, C c, C s, size_t *n)
F(fmi2SerializeFMUstate, C c, C s, char *b, size_t n)
F(fmi2DeSerializeFMUstate, C c, const char *b, size_t n, C *s)
F(fmi2GetDirectionalDerivative, C c, const unsigned *a, size_t b, const unsigned *d, size_t e, const double *g, double *h)
F(fmi2SetRealInputDerivatives, C c, const unsigned *vr, size_t n, const int *o, const double *v)
F(fmi2GetRealOutputDerivatives, C c, const unsigned *vr, size_t n, const int *o, double *v)
F(fmi2DoStep, C c, double t, double h, int x)
#ifndef OMIT_CANCEL_STEP
F(fmi2CancelStep, C c)
#endif
F(fmi2GetStatus, C c, int k, int *v)
F(fmi2GetRealStatus, C c, int k, double *v)
F(fmi2GetIntegerStatus, C c, int k, int *v)
F(fmi2GetBooleanStatus, C c, int k, int *v)
F(fmi2GetStringStatus, C c, int k, const char **v)
