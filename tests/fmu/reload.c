/* Loads and unloads the DARTS FMU library again and again in one process, as a master that opens
   and closes FMUs does: each cycle is dlopen, fmi2Instantiate, fmi2SetupExperiment, Enter/Exit
   Initialization Mode, 10 fmi2DoStep of 1.5 ms, fmi2Terminate, fmi2FreeInstance, dlclose. Prints
   one JSON object: the cycles, the resident memory (kB, /proc/self/statm) and the heap in use (kB,
   mallinfo2) after the warm-up cycles and at the end, and after how many dlclose calls the library
   was still mapped (/proc/self/maps); on stderr, the resident memory every 10 cycles.

   With THREAD = "thread", every cycle runs on one worker thread that lives through them all, as
   in a master whose worker threads call the FMU (libcosim does): a thread-local destructor that
   the library registered there would keep it loaded until that thread ends.

   Build: cc -O1 -o reload tests/fmu/reload.c -ldl -lpthread
   Run:   ./reload EXTRACTED_FMU_DIR [CYCLES [WARMUP [main|thread]]]   (1000, 20, main by default) */
#include <dlfcn.h>
#include <malloc.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

typedef void *fmi2Component;
typedef int fmi2Status;
typedef struct {
    void (*logger)(void *, const char *, fmi2Status, const char *, const char *, ...);
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void (*stepFinished)(void *, fmi2Status);
    void *componentEnvironment;
} fmi2CallbackFunctions;

static long messages, errors;

/* fmi2CallbackLogger is variadic: the message is a format for the arguments that follow. */
static void logger(void *env, const char *name, fmi2Status status, const char *category, const char *message, ...) {
    (void)env;
    messages++;
    if (status < 2) return; /* fmi2OK, fmi2Warning */
    errors++;
    va_list args;
    va_start(args, message);
    fprintf(stderr, "[%s] %s (status %d): ", name ? name : "?", category ? category : "?", status);
    vfprintf(stderr, message, args);
    fputc('\n', stderr);
    va_end(args);
}

/* Resident memory after malloc_trim: glibc keeps freed memory of its arenas (the FMU's matrices
   are freed at fmi2FreeInstance) or returns it depending on fragmentation, a swing of several MB
   from one cycle to the next that is no leak; trimmed, only what is still allocated or mapped
   counts. */
static long rss_kb(void) {
    malloc_trim(0);
    long size = 0, resident = 0;
    FILE *f = fopen("/proc/self/statm", "r");
    if (!f || fscanf(f, "%ld %ld", &size, &resident) != 2) {
        fprintf(stderr, "cannot read /proc/self/statm\n");
        exit(1);
    }
    fclose(f);
    return resident * (sysconf(_SC_PAGESIZE) / 1024);
}

/* What the program has allocated with malloc and not freed (kB), over every arena. */
static long heap_kb(void) {
    struct mallinfo2 m = mallinfo2();
    return (long)((m.uordblks + m.hblkhd) / 1024);
}

/* Whether a mapping of a file whose path ends in `name` is in /proc/self/maps. */
static int mapped(const char *name) {
    char line[8192];
    size_t n = strlen(name);
    int found = 0;
    FILE *f = fopen("/proc/self/maps", "r");
    if (!f) {
        fprintf(stderr, "cannot read /proc/self/maps\n");
        exit(1);
    }
    while (fgets(line, sizeof line, f)) {
        line[strcspn(line, "\n")] = 0;
        size_t len = strlen(line);
        if (len >= n && strcmp(line + len - n, name) == 0) found = 1;
    }
    fclose(f);
    return found;
}

static char *guid_of(const char *dir) {
    static char guid[256];
    static char text[1 << 20];
    char path[4096];
    snprintf(path, sizeof path, "%s/modelDescription.xml", dir);
    FILE *f = fopen(path, "r");
    if (!f) return NULL;
    size_t n = fread(text, 1, sizeof text - 1, f);
    fclose(f);
    text[n] = 0;
    char *g = strstr(text, "guid=\"");
    if (!g) return NULL;
    g += 6;
    char *e = strchr(g, '"');
    if (!e || e - g >= (long)sizeof guid) return NULL;
    memcpy(guid, g, e - g);
    guid[e - g] = 0;
    return guid;
}

#define SYM(h, name)                                                  \
    ({                                                                \
        void *p_ = dlsym(h, name);                                    \
        if (!p_) {                                                    \
            fprintf(stderr, "cycle %d: %s: %s\n", cycle, name, dlerror()); \
            return 1;                                                 \
        }                                                             \
        p_;                                                           \
    })

/* One cycle; 0 when every call succeeded. */
static int cycle_once(int cycle, const char *lib, const char *guid, const char *resources) {
    void *h = dlopen(lib, RTLD_NOW | RTLD_LOCAL);
    if (!h) {
        fprintf(stderr, "cycle %d: dlopen: %s\n", cycle, dlerror());
        return 1;
    }
    fmi2Component (*instantiate)(const char *, int, const char *, const char *, const fmi2CallbackFunctions *, int,
                                 int) = SYM(h, "fmi2Instantiate");
    fmi2Status (*setup)(fmi2Component, int, double, double, int, double) = SYM(h, "fmi2SetupExperiment");
    fmi2Status (*enter)(fmi2Component) = SYM(h, "fmi2EnterInitializationMode");
    fmi2Status (*exit_)(fmi2Component) = SYM(h, "fmi2ExitInitializationMode");
    fmi2Status (*do_step)(fmi2Component, double, double, int) = SYM(h, "fmi2DoStep");
    fmi2Status (*get_real)(fmi2Component, const unsigned *, size_t, double *) = SYM(h, "fmi2GetReal");
    fmi2Status (*terminate)(fmi2Component) = SYM(h, "fmi2Terminate");
    void (*free_instance)(fmi2Component) = SYM(h, "fmi2FreeInstance");
    fmi2CallbackFunctions cb = {logger, calloc, free, NULL, NULL};
    fmi2Component c = instantiate("reload", 1 /* fmi2CoSimulation */, guid, resources, &cb, 0, 1 /* loggingOn */);
    if (!c) {
        fprintf(stderr, "cycle %d: fmi2Instantiate returned NULL\n", cycle);
        return 1;
    }
    if (setup(c, 0, 0.0, 0.0, 0, 0.0) || enter(c) || exit_(c)) {
        fprintf(stderr, "cycle %d: initialization failed\n", cycle);
        return 1;
    }
    double dt = 0.0015, f = 0.0;
    unsigned vr = 1001; /* wheel[1].contact_force */
    for (int k = 0; k < 10; k++) {
        if (do_step(c, k * dt, dt, 1)) {
            fprintf(stderr, "cycle %d: fmi2DoStep %d failed\n", cycle, k);
            return 1;
        }
    }
    if (get_real(c, &vr, 1, &f) || !(f > 1e4 && f < 1e6)) {
        fprintf(stderr, "cycle %d: wheel[1].contact_force %g after 10 steps\n", cycle, f);
        return 1;
    }
    if (terminate(c)) {
        fprintf(stderr, "cycle %d: fmi2Terminate failed\n", cycle);
        return 1;
    }
    free_instance(c);
    if (dlclose(h)) {
        fprintf(stderr, "cycle %d: dlclose: %s\n", cycle, dlerror());
        return 1;
    }
    return 0;
}

struct run {
    const char *dir;
    int cycles, warmup, rc;
};

static int run_cycles(const char *dir, int cycles, int warmup);

static void *worker(void *p) {
    struct run *r = p;
    r->rc = run_cycles(r->dir, r->cycles, r->warmup);
    return NULL;
}

int main(int argc, char **argv) {
    /* One malloc arena for every thread: malloc_trim returns the free top of the main arena but
       not that of a thread's arena, which would leave MBs of free memory resident at random. */
    mallopt(M_ARENA_MAX, 1);
    if (argc < 2) {
        fprintf(stderr, "usage: %s EXTRACTED_FMU_DIR [CYCLES [WARMUP [main|thread]]]\n", argv[0]);
        return 2;
    }
    struct run r = {argv[1], argc > 2 ? atoi(argv[2]) : 1000, argc > 3 ? atoi(argv[3]) : 20, 0};
    if (argc > 4 && strcmp(argv[4], "thread") == 0) {
        pthread_t t;
        if (pthread_create(&t, NULL, worker, &r) || pthread_join(t, NULL)) {
            fprintf(stderr, "cannot run the worker thread\n");
            return 1;
        }
        return r.rc;
    }
    if (argc > 4 && strcmp(argv[4], "main") != 0) {
        fprintf(stderr, "the fourth argument is main or thread, not %s\n", argv[4]);
        return 2;
    }
    return run_cycles(r.dir, r.cycles, r.warmup);
}

static int run_cycles(const char *dir, int cycles, int warmup) {
    char lib[4096], resources[4096];
    snprintf(lib, sizeof lib, "%s/binaries/linux64/darts.so", dir);
    snprintf(resources, sizeof resources, "file://%s/resources", dir);
    const char *guid = guid_of(dir);
    if (!guid) {
        fprintf(stderr, "no guid in %s/modelDescription.xml\n", dir);
        return 1;
    }
    if (mapped("/darts.so")) {
        fprintf(stderr, "darts.so is mapped before the first dlopen\n");
        return 1;
    }
    long rss_warm = 0, heap_warm = 0;
    enum { MAX_SERIES = 1000 };
    static long series[MAX_SERIES];
    int nseries = 0;
    int still_mapped = 0, first_still_mapped = -1;
    for (int i = 0; i < cycles; i++) {
        if (cycle_once(i, lib, guid, resources)) return 1;
        if (mapped("/darts.so")) {
            if (first_still_mapped < 0) first_still_mapped = i;
            still_mapped++;
        }
        if (i + 1 == warmup) {
            rss_warm = rss_kb();
            heap_warm = heap_kb();
        }
        if ((i + 1) % 10 == 0 && nseries < MAX_SERIES) series[nseries++] = rss_kb();
    }
    long rss_end = rss_kb(), heap_end = heap_kb();
    printf("{\"cycles\": %d, \"warmup\": %d, \"rss_after_warmup_kb\": %ld, \"rss_end_kb\": %ld, "
           "\"heap_after_warmup_kb\": %ld, \"heap_end_kb\": %ld, "
           "\"mapped_after_dlclose\": %d, \"first_mapped_after_dlclose\": %d, \"messages\": %ld, "
           "\"errors\": %ld}\n",
           cycles, warmup, rss_warm, rss_end, heap_warm, heap_end, still_mapped, first_still_mapped, messages, errors);
    fflush(stdout);
    fprintf(stderr, "rss every 10 cycles:");
    for (int k = 0; k < nseries; k++) fprintf(stderr, " %ld", series[k]);
    fprintf(stderr, "\n");
    return 0;
}
