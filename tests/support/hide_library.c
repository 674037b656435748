/* Preloaded by tests that need a machine without some shared library (tests/app/
 * missing_pieces_test.cpp): dlopen of a name containing CLIPHUD_TEST_HIDE_LIBRARY fails as if
 * the file were not installed, and dlerror says so. Everything else goes to the real dlopen. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <stdlib.h>
#include <string.h>

static const char* gError;

void* dlopen(const char* file, int mode) {
    static void* (*realDlopen)(const char*, int);
    const char* hidden = getenv("CLIPHUD_TEST_HIDE_LIBRARY");
    if (file != NULL && hidden != NULL && *hidden != '\0' && strstr(file, hidden) != NULL) {
        gError = "cannot open shared object file: No such file or directory (hidden by the test)";
        return NULL;
    }
    if (realDlopen == NULL) {
        realDlopen = (void* (*)(const char*, int))dlsym(RTLD_NEXT, "dlopen");
    }
    return realDlopen(file, mode);
}

char* dlerror(void) {
    static char* (*realDlerror)(void);
    if (gError != NULL) {
        const char* e = gError;
        gError = NULL;
        return (char*)e;
    }
    if (realDlerror == NULL) {
        realDlerror = (char* (*)(void))dlsym(RTLD_NEXT, "dlerror");
    }
    return realDlerror();
}
