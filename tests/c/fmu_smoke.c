/* A C program that links a seedsim unit's shared library through its cbindgen header,
 * instantiates it, steps it and checks an output value.
 *
 *   fmu_smoke RESOURCES_DIR STEP N_STEPS OUTPUT MIN MAX [NAME=VALUE]...
 *
 * The unit's header is chosen at compile time: cc -DUNIT_HEADER='"fmu_dem.h"' -I... .
 * NAME=VALUE pairs are set before initialization (parameters and inputs). The GUID and the
 * value references are read from the modelDescription.xml the unit itself generates through
 * fmuCoreModelDescription. Exit status 0 when OUTPUT after N_STEPS steps lies in [MIN, MAX].
 */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include UNIT_HEADER

static void logger(fmi2ComponentEnvironment env, fmi2String name, enum fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    (void)env;
    char text[4096];
    va_list ap;
    va_start(ap, message);
    vsnprintf(text, sizeof text, message, ap);
    va_end(ap);
    fprintf(stderr, "[%s %d %s] %s\n", name, (int)status, category, text);
}

/* The value reference of a variable, from the generated XML. */
static long value_reference(const char *xml, const char *name) {
    char key[512];
    snprintf(key, sizeof key, "name=\"%s\" valueReference=\"", name);
    const char *p = strstr(xml, key);
    return p ? strtol(p + strlen(key), NULL, 10) : -1;
}

static int check(enum fmi2Status s, const char *call) {
    if (s != fmi2OK) {
        fprintf(stderr, "%s returned %d\n", call, (int)s);
        exit(2);
    }
    return 0;
}

int main(int argc, char **argv) {
    if (argc < 7) {
        fprintf(stderr, "usage: %s RESOURCES_DIR STEP N_STEPS OUTPUT MIN MAX [NAME=VALUE]...\n", argv[0]);
        return 64;
    }
    const char *res = argv[1];
    double h = atof(argv[2]);
    int n = atoi(argv[3]);
    const char *output = argv[4];
    double lo = atof(argv[5]), hi = atof(argv[6]);

    int64_t len = fmuCoreModelDescription(res, NULL, 0);
    if (len < 0) {
        char msg[4096];
        fmuCoreModelDescription(res, msg, sizeof msg);
        fprintf(stderr, "fmuCoreModelDescription: %s\n", msg);
        return 2;
    }
    char *xml = malloc((size_t)len + 1);
    fmuCoreModelDescription(res, xml, (size_t)len + 1);
    const char *g = strstr(xml, "guid=\"");
    char guid[64] = {0};
    if (!g) return 2;
    strncpy(guid, g + 6, 38);

    char uri[4096];
    snprintf(uri, sizeof uri, "file://%s", res);
    fmi2CallbackFunctions cb = {logger, NULL, NULL, NULL, NULL};
    fmi2Component c = fmi2Instantiate("smoke", 1, guid, uri, &cb, 0, 0);
    if (!c) {
        fprintf(stderr, "fmi2Instantiate returned NULL\n");
        return 2;
    }
    printf("%s %s, types platform %s\n", fmi2GetVersion(), guid, fmi2GetTypesPlatform());
    for (int k = 7; k < argc; k++) {
        char name[512];
        const char *eq = strchr(argv[k], '=');
        if (!eq) return 64;
        snprintf(name, sizeof name, "%.*s", (int)(eq - argv[k]), argv[k]);
        long vr = value_reference(xml, name);
        if (vr < 0) {
            fprintf(stderr, "no variable %s\n", name);
            return 2;
        }
        fmi2ValueReference r = (fmi2ValueReference)vr;
        fmi2Real v = atof(eq + 1);
        check(fmi2SetReal(c, &r, 1, &v), "fmi2SetReal");
    }
    check(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), "fmi2SetupExperiment");
    check(fmi2EnterInitializationMode(c), "fmi2EnterInitializationMode");
    check(fmi2ExitInitializationMode(c), "fmi2ExitInitializationMode");
    for (int k = 0; k < n; k++) check(fmi2DoStep(c, k * h, h, 1), "fmi2DoStep");
    long vr = value_reference(xml, output);
    if (vr < 0) {
        fprintf(stderr, "no variable %s\n", output);
        return 2;
    }
    fmi2ValueReference r = (fmi2ValueReference)vr;
    fmi2Real y = 0;
    check(fmi2GetReal(c, &r, 1, &y), "fmi2GetReal");
    /* A call in the wrong state is refused, not a crash. */
    if (fmi2EnterInitializationMode(c) != fmi2Error) {
        fprintf(stderr, "fmi2EnterInitializationMode after initialization was not refused\n");
        return 3;
    }
    fmi2FreeInstance(c);
    free(xml);
    printf("%s = %.17g after %d steps of %g s (expected in [%g, %g])\n", output, y, n, h, lo, hi);
    return (y >= lo && y <= hi) ? 0 : 1;
}
