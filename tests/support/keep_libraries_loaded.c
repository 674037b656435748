/* Preloaded into the sanitizer test run only. Mesa unloads its driver at eglTerminate and
 * glvnd teardown; memory still held by the unloaded library's globals then looks leaked to
 * LeakSanitizer, with stacks it cannot symbolise. Keeping every library loaded until exit makes
 * those blocks reachable again, so LeakSanitizer reports only real leaks (in our code too). */
int dlclose(void* handle) {
    (void)handle;
    return 0;
}
