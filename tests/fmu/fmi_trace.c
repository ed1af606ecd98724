/* An FMI 2.0 Co-Simulation library that records every call a master makes and forwards it to the
   real FMU library. The FMU tests build it as binaries/linux64/darts.so of a copy of the FMU whose
   real library is renamed darts_real.so, so that any master (fmpy, libcosim, Ecos) can be watched
   with no hook of its own.

   Build: cc -shared -fPIC -O1 -o darts.so tests/fmu/fmi_trace.c -ldl -lpthread
   Environment: DARTS_FMI_TRACE=FILE, where one JSON object per call is appended:
     {"f": "fmi2GetReal", "c": 1, "vr": [1001], "v": [83350.1], "s": 0}
   ("c": the instance, numbered from 1 in the order of fmi2Instantiate; "s": the status returned;
   "v": the values set, or the values got when the call returned fmi2OK or fmi2Warning). */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <math.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef void *fmi2Component;
typedef void *fmi2FMUstate;
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Integer;
typedef int fmi2Boolean;
typedef const char *fmi2String;
typedef char fmi2Byte;
typedef int fmi2Status;
typedef int fmi2Type;
typedef int fmi2StatusKind;

static pthread_once_t once = PTHREAD_ONCE_INIT;
static pthread_mutex_t lock = PTHREAD_MUTEX_INITIALIZER;
static void *real;
static FILE *out;
static void open_trace(void);

/* instance -> number, in the order of fmi2Instantiate */
#define MAX_INSTANCES 4096
static fmi2Component instances[MAX_INSTANCES];
static int ninstances;

static void load(void) {
    Dl_info info;
    char path[4096];
    if (!dladdr((void *)load, &info) || !info.dli_fname) {
        fprintf(stderr, "fmi_trace: dladdr failed\n");
        abort();
    }
    snprintf(path, sizeof path, "%s", info.dli_fname);
    char *slash = strrchr(path, '/');
    snprintf(slash ? slash + 1 : path, sizeof path - (slash ? slash + 1 - path : 0), "darts_real.so");
    real = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!real) {
        fprintf(stderr, "fmi_trace: %s\n", dlerror());
        abort();
    }
}

/* The trace file: DARTS_FMI_TRACE as it is now (a test may change it while the library stays
   loaded), /dev/null when unset. Called with the lock held. */
static void open_trace(void) {
    static char current[4096];
    const char *file = getenv("DARTS_FMI_TRACE");
    if (!file || !*file) file = "/dev/null";
    if (out && strcmp(file, current) == 0) return;
    if (out) fclose(out);
    snprintf(current, sizeof current, "%s", file);
    out = fopen(file, "a");
    if (!out) {
        fprintf(stderr, "fmi_trace: cannot open %s\n", file);
        abort();
    }
}

static void *sym(const char *name) {
    pthread_once(&once, load);
    void *p = dlsym(real, name);
    if (!p) {
        fprintf(stderr, "fmi_trace: %s is missing in darts_real.so\n", name);
        abort();
    }
    return p;
}

static int number(fmi2Component c) {
    for (int i = 0; i < ninstances; i++)
        if (instances[i] == c) return i + 1;
    return 0;
}

/* Writes `{"f": NAME, "c": N, ` and leaves the lock held; end() closes the object. */
static void begin(const char *name, fmi2Component c) {
    pthread_mutex_lock(&lock);
    open_trace();
    fprintf(out, "{\"f\": \"%s\", \"c\": %d", name, number(c));
}

static void end(fmi2Status s) {
    fprintf(out, ", \"s\": %d}\n", s);
    fflush(out);
    pthread_mutex_unlock(&lock);
}

static void real_value(double v) {
    if (isnan(v)) fputs("NaN", out);
    else if (isinf(v)) fputs(v > 0 ? "Infinity" : "-Infinity", out);
    else fprintf(out, "%.17g", v);
}

static void string_value(const char *s) {
    if (!s) {
        fputs("null", out);
        return;
    }
    fputc('"', out);
    for (; *s; s++) {
        if (*s == '"' || *s == '\\') fprintf(out, "\\%c", *s);
        else if ((unsigned char)*s < 0x20) fprintf(out, "\\u%04x", *s);
        else fputc(*s, out);
    }
    fputc('"', out);
}

static void key_real(const char *key, double v) {
    fprintf(out, ", \"%s\": ", key);
    real_value(v);
}

static void vrs(const fmi2ValueReference vr[], size_t n) {
    fputs(", \"vr\": [", out);
    for (size_t i = 0; i < n && vr; i++) fprintf(out, i ? ", %u" : "%u", vr[i]);
    fputc(']', out);
}

static void reals(const fmi2Real v[], size_t n) {
    fputs(", \"v\": [", out);
    for (size_t i = 0; i < n && v; i++) {
        if (i) fputs(", ", out);
        real_value(v[i]);
    }
    fputc(']', out);
}

static void ints(const int v[], size_t n) {
    fputs(", \"v\": [", out);
    for (size_t i = 0; i < n && v; i++) fprintf(out, i ? ", %d" : "%d", v[i]);
    fputc(']', out);
}

static void strings(const fmi2String v[], size_t n) {
    fputs(", \"v\": [", out);
    for (size_t i = 0; i < n && v; i++) {
        if (i) fputs(", ", out);
        string_value(v[i]);
    }
    fputc(']', out);
}

#define OK(s) ((s) == 0 || (s) == 1)

const char *fmi2GetTypesPlatform(void) {
    const char *(*f)(void) = sym("fmi2GetTypesPlatform");
    const char *r = f();
    begin("fmi2GetTypesPlatform", NULL);
    end(0);
    return r;
}

const char *fmi2GetVersion(void) {
    const char *(*f)(void) = sym("fmi2GetVersion");
    const char *r = f();
    begin("fmi2GetVersion", NULL);
    end(0);
    return r;
}

fmi2Component fmi2Instantiate(fmi2String name, fmi2Type type, fmi2String guid, fmi2String resources,
                              const void *functions, fmi2Boolean visible, fmi2Boolean logging_on) {
    fmi2Component (*f)(fmi2String, fmi2Type, fmi2String, fmi2String, const void *, fmi2Boolean, fmi2Boolean) =
        sym("fmi2Instantiate");
    fmi2Component c = f(name, type, guid, resources, functions, visible, logging_on);
    pthread_mutex_lock(&lock);
    if (c && ninstances < MAX_INSTANCES) instances[ninstances++] = c;
    pthread_mutex_unlock(&lock);
    begin("fmi2Instantiate", c);
    fputs(", \"name\": ", out);
    string_value(name);
    fputs(", \"resources\": ", out);
    string_value(resources);
    fprintf(out, ", \"type\": %d, \"visible\": %d, \"loggingOn\": %d", type, visible, logging_on);
    end(c ? 0 : 3);
    return c;
}

void fmi2FreeInstance(fmi2Component c) {
    void (*f)(fmi2Component) = sym("fmi2FreeInstance");
    begin("fmi2FreeInstance", c);
    end(0);
    f(c);
}

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean on, size_t n, const fmi2String categories[]) {
    fmi2Status (*f)(fmi2Component, fmi2Boolean, size_t, const fmi2String[]) = sym("fmi2SetDebugLogging");
    fmi2Status s = f(c, on, n, categories);
    begin("fmi2SetDebugLogging", c);
    fprintf(out, ", \"on\": %d", on);
    strings(categories, n);
    end(s);
    return s;
}

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean tol_defined, fmi2Real tol, fmi2Real start,
                               fmi2Boolean stop_defined, fmi2Real stop) {
    fmi2Status (*f)(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean, fmi2Real) =
        sym("fmi2SetupExperiment");
    fmi2Status s = f(c, tol_defined, tol, start, stop_defined, stop);
    begin("fmi2SetupExperiment", c);
    fprintf(out, ", \"toleranceDefined\": %d", tol_defined);
    key_real("tolerance", tol);
    key_real("startTime", start);
    fprintf(out, ", \"stopTimeDefined\": %d", stop_defined);
    key_real("stopTime", stop);
    end(s);
    return s;
}

#define PLAIN(NAME)                                        \
    fmi2Status NAME(fmi2Component c) {                     \
        fmi2Status (*f)(fmi2Component) = sym(#NAME);       \
        fmi2Status s = f(c);                               \
        begin(#NAME, c);                                   \
        end(s);                                            \
        return s;                                          \
    }
PLAIN(fmi2EnterInitializationMode)
PLAIN(fmi2ExitInitializationMode)
PLAIN(fmi2Terminate)
PLAIN(fmi2Reset)
PLAIN(fmi2CancelStep)

#define GET(NAME, T, WRITE)                                                         \
    fmi2Status NAME(fmi2Component c, const fmi2ValueReference vr[], size_t n, T v[]) { \
        fmi2Status (*f)(fmi2Component, const fmi2ValueReference[], size_t, T[]) = sym(#NAME); \
        fmi2Status s = f(c, vr, n, v);                                              \
        begin(#NAME, c);                                                            \
        vrs(vr, n);                                                                 \
        if (OK(s)) WRITE(v, n);                                                     \
        end(s);                                                                     \
        return s;                                                                   \
    }
#define SET(NAME, T, WRITE)                                                               \
    fmi2Status NAME(fmi2Component c, const fmi2ValueReference vr[], size_t n, const T v[]) { \
        fmi2Status (*f)(fmi2Component, const fmi2ValueReference[], size_t, const T[]) = sym(#NAME); \
        fmi2Status s = f(c, vr, n, v);                                                    \
        begin(#NAME, c);                                                                  \
        vrs(vr, n);                                                                       \
        WRITE(v, n);                                                                      \
        end(s);                                                                           \
        return s;                                                                         \
    }
GET(fmi2GetReal, fmi2Real, reals)
GET(fmi2GetInteger, fmi2Integer, ints)
GET(fmi2GetBoolean, fmi2Boolean, ints)
GET(fmi2GetString, fmi2String, strings)
SET(fmi2SetReal, fmi2Real, reals)
SET(fmi2SetInteger, fmi2Integer, ints)
SET(fmi2SetBoolean, fmi2Boolean, ints)
SET(fmi2SetString, fmi2String, strings)

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *state) {
    fmi2Status (*f)(fmi2Component, fmi2FMUstate *) = sym("fmi2GetFMUstate");
    fmi2Status s = f(c, state);
    begin("fmi2GetFMUstate", c);
    end(s);
    return s;
}

fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate state) {
    fmi2Status (*f)(fmi2Component, fmi2FMUstate) = sym("fmi2SetFMUstate");
    fmi2Status s = f(c, state);
    begin("fmi2SetFMUstate", c);
    end(s);
    return s;
}

fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *state) {
    fmi2Status (*f)(fmi2Component, fmi2FMUstate *) = sym("fmi2FreeFMUstate");
    fmi2Status s = f(c, state);
    begin("fmi2FreeFMUstate", c);
    end(s);
    return s;
}

fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate state, size_t *size) {
    fmi2Status (*f)(fmi2Component, fmi2FMUstate, size_t *) = sym("fmi2SerializedFMUstateSize");
    fmi2Status s = f(c, state, size);
    begin("fmi2SerializedFMUstateSize", c);
    end(s);
    return s;
}

fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate state, fmi2Byte bytes[], size_t size) {
    fmi2Status (*f)(fmi2Component, fmi2FMUstate, fmi2Byte[], size_t) = sym("fmi2SerializeFMUstate");
    fmi2Status s = f(c, state, bytes, size);
    begin("fmi2SerializeFMUstate", c);
    end(s);
    return s;
}

fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte bytes[], size_t size, fmi2FMUstate *state) {
    fmi2Status (*f)(fmi2Component, const fmi2Byte[], size_t, fmi2FMUstate *) = sym("fmi2DeSerializeFMUstate");
    fmi2Status s = f(c, bytes, size, state);
    begin("fmi2DeSerializeFMUstate", c);
    end(s);
    return s;
}

fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference unknown[], size_t nu,
                                        const fmi2ValueReference known[], size_t nk, const fmi2Real dv_known[],
                                        fmi2Real dv_unknown[]) {
    fmi2Status (*f)(fmi2Component, const fmi2ValueReference[], size_t, const fmi2ValueReference[], size_t,
                    const fmi2Real[], fmi2Real[]) = sym("fmi2GetDirectionalDerivative");
    fmi2Status s = f(c, unknown, nu, known, nk, dv_known, dv_unknown);
    begin("fmi2GetDirectionalDerivative", c);
    end(s);
    return s;
}

fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                       const fmi2Integer order[], const fmi2Real v[]) {
    fmi2Status (*f)(fmi2Component, const fmi2ValueReference[], size_t, const fmi2Integer[], const fmi2Real[]) =
        sym("fmi2SetRealInputDerivatives");
    fmi2Status s = f(c, vr, n, order, v);
    begin("fmi2SetRealInputDerivatives", c);
    vrs(vr, n);
    reals(v, n);
    end(s);
    return s;
}

fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                        const fmi2Integer order[], fmi2Real v[]) {
    fmi2Status (*f)(fmi2Component, const fmi2ValueReference[], size_t, const fmi2Integer[], fmi2Real[]) =
        sym("fmi2GetRealOutputDerivatives");
    fmi2Status s = f(c, vr, n, order, v);
    begin("fmi2GetRealOutputDerivatives", c);
    vrs(vr, n);
    end(s);
    return s;
}

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real t, fmi2Real h, fmi2Boolean no_prior) {
    fmi2Status (*f)(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean) = sym("fmi2DoStep");
    fmi2Status s = f(c, t, h, no_prior);
    begin("fmi2DoStep", c);
    key_real("t", t);
    key_real("h", h);
    fprintf(out, ", \"noSetFMUStatePriorToCurrentPoint\": %d", no_prior);
    end(s);
    return s;
}

#define STATUS(NAME, T)                                              \
    fmi2Status NAME(fmi2Component c, const fmi2StatusKind k, T *v) { \
        fmi2Status (*f)(fmi2Component, const fmi2StatusKind, T *) = sym(#NAME); \
        fmi2Status s = f(c, k, v);                                   \
        begin(#NAME, c);                                             \
        fprintf(out, ", \"kind\": %d", k);                           \
        end(s);                                                      \
        return s;                                                    \
    }
STATUS(fmi2GetStatus, fmi2Status)
STATUS(fmi2GetRealStatus, fmi2Real)
STATUS(fmi2GetIntegerStatus, fmi2Integer)
STATUS(fmi2GetBooleanStatus, fmi2Boolean)
STATUS(fmi2GetStringStatus, fmi2String)
