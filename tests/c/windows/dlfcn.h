/*
 * The few dlfcn.h calls the C tests make, over LoadLibrary and GetProcAddress, so that
 * the same sources build with mingw for Windows (used only by the tests).
 */
#ifndef TESTS_WINDOWS_DLFCN_H
#define TESTS_WINDOWS_DLFCN_H

#include <stdio.h>

/* kernel32's loader, declared by hand: windows.h would clash with the FMI function
 * pointer names (GetVersion). */
__declspec(dllimport) void *__stdcall LoadLibraryA(const char *file);
__declspec(dllimport) void *__stdcall GetProcAddress(void *module, const char *name);
__declspec(dllimport) int __stdcall FreeLibrary(void *module);
__declspec(dllimport) unsigned long __stdcall GetLastError(void);

#define RTLD_NOW 2
#define RTLD_LOCAL 0

static char dlfcn_message[64];

static void *dlopen(const char *file, int mode) {
    (void)mode;
    return LoadLibraryA(file);
}

static void *dlsym(void *library, const char *name) {
    return GetProcAddress(library, name);
}

static int dlclose(void *library) { return FreeLibrary(library) ? 0 : 1; }

static const char *dlerror(void) {
    snprintf(dlfcn_message, sizeof dlfcn_message, "Windows error %lu", (unsigned long)GetLastError());
    return dlfcn_message;
}

#endif
