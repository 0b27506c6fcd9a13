/* A tiny C importer, for Linux (dlopen) and Windows (LoadLibrary). Including both the
 * official fmi2Functions.h and the header cbindgen writes for our exports makes any signature
 * drift a compile error ("conflicting types").
 * At run time it loads the shared library, checks that a wrong GUID is refused with a logged
 * message, instantiates the model of <GUID>, sets the String parameters given as
 * <vr>=<text>, runs from 0 s to <stopTime> in steps of <stepSize>, prints the Reals of the
 * value references given as <vr>, and checks that a null value-reference array and a zero
 * step size are refused with a logged message.
 * Usage: importer <library> <GUID> <resourceURI> <stopTime> <stepSize> [<vr>=<text>]... [<vr>]...
 * Prints "ok" and then "<vr>=<value>" per Real asked for, and exits 0 on success. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifdef _WIN32
#include <windows.h>
#define OPEN(path) LoadLibraryA(path)
/* FARPROC to the generic function-pointer type first: a direct cast warns. */
#define SYMBOL(lib, name) ((void (*)(void))GetProcAddress(lib, name))
typedef HMODULE Library;
#else
#include <dlfcn.h>
#define OPEN(path) dlopen(path, RTLD_NOW | RTLD_LOCAL)
#define SYMBOL(lib, name) dlsym(lib, name)
typedef void *Library;
#endif

#include "fmi2Functions.h"
#include "flexiloco_fmi2.h"

#define MAX_ARGS 1024

static int errors_logged = 0;
static char last_message[2048];

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    va_list ap;
    (void)env; (void)name; (void)category;
    va_start(ap, message);
    vsnprintf(last_message, sizeof last_message, message, ap);
    va_end(ap);
    if (status == fmi2Error) errors_logged++;
}

#define LOAD(f) f##TYPE *f##_ = (f##TYPE *)SYMBOL(lib, #f); \
    if (!f##_) { fprintf(stderr, "missing symbol %s\n", #f); return 1; }
#define CHECK(cond) if (!(cond)) { fprintf(stderr, "failed: %s (last message: %s)\n", #cond, last_message); return 1; }

int main(int argc, char **argv) {
    Library lib;
    fmi2CallbackFunctions cb = { logger, calloc, free, NULL, NULL };
    fmi2Component c;
    fmi2ValueReference out_vr[MAX_ARGS];
    fmi2Real out[MAX_ARGS];
    size_t n_out = 0;
    double stop, h;
    long i, steps;
    if (argc < 6 || argc - 6 > MAX_ARGS) {
        fprintf(stderr, "usage: importer <library> <GUID> <resourceURI> <stopTime> <stepSize> "
                        "[<vr>=<text>]... [<vr>]...\n");
        return 2;
    }
    stop = atof(argv[4]);
    h = atof(argv[5]);
    CHECK(stop >= 0.0 && h > 0.0);
    steps = (long)(stop / h + 0.5);
    lib = OPEN(argv[1]);
    if (!lib) { fprintf(stderr, "cannot load %s\n", argv[1]); return 1; }
    {
        LOAD(fmi2Instantiate) LOAD(fmi2FreeInstance) LOAD(fmi2SetupExperiment)
        LOAD(fmi2EnterInitializationMode) LOAD(fmi2ExitInitializationMode) LOAD(fmi2DoStep)
        LOAD(fmi2GetReal) LOAD(fmi2SetString) LOAD(fmi2GetVersion)
        CHECK(strcmp(fmi2GetVersion_(), "2.0") == 0);
        CHECK(fmi2Instantiate_("bad", fmi2CoSimulation, "{not-a-guid}", "", &cb, fmi2False, fmi2False) == NULL);
        CHECK(errors_logged == 1 && strstr(last_message, "{not-a-guid}") != NULL);
        c = fmi2Instantiate_("c", fmi2CoSimulation, argv[2], argv[3], &cb, fmi2False, fmi2False);
        CHECK(c != NULL);
        for (i = 6; i < argc; i++) {
            char *eq = strchr(argv[i], '=');
            if (eq) {
                const fmi2ValueReference vr = (fmi2ValueReference)strtoul(argv[i], NULL, 10);
                const fmi2String text = eq + 1;
                CHECK(fmi2SetString_(c, &vr, 1, &text) == fmi2OK);
            } else {
                out_vr[n_out++] = (fmi2ValueReference)strtoul(argv[i], NULL, 10);
            }
        }
        CHECK(fmi2SetupExperiment_(c, fmi2False, 0.0, 0.0, fmi2False, 0.0) == fmi2OK);
        CHECK(fmi2EnterInitializationMode_(c) == fmi2OK);
        CHECK(fmi2ExitInitializationMode_(c) == fmi2OK);
        for (i = 0; i < steps; i++) CHECK(fmi2DoStep_(c, i * h, h, fmi2True) == fmi2OK);
        CHECK(fmi2GetReal_(c, out_vr, n_out, out) == fmi2OK);
        CHECK(fmi2GetReal_(c, NULL, 1, out) == fmi2Error);
        CHECK(fmi2DoStep_(c, steps * h, 0.0, fmi2True) == fmi2Error);
        CHECK(strstr(last_message, "fmi2DoStep") != NULL);
        fmi2FreeInstance_(c);
    }
    printf("ok\n");
    for (i = 0; i < (long)n_out; i++) printf("%lu=%.17g\n", (unsigned long)out_vr[i], out[i]);
    return 0;
}
