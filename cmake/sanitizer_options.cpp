// Built into every executable of a sanitized build (STEREOVP_SANITIZE), so the
// defaults hold however it is started (ctest, pytest, by hand, test discovery).
// An ASAN_OPTIONS / UBSAN_OPTIONS in the environment still overrides them.

// halt_on_error: the first report fails the run. detect_leaks=0: LeakSanitizer
// dies while scanning SystemC's coroutine stacks (QuickThreads, allocated by
// the kernel and switched to by hand), so leaks are not checked.
extern "C" const char* __asan_default_options() { return "halt_on_error=1:detect_leaks=0"; }
extern "C" const char* __ubsan_default_options() { return "halt_on_error=1:print_stacktrace=1"; }
