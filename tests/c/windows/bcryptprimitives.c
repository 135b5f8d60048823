/*
 * A stand-in for Windows' bcryptprimitives.dll, which Wine 8.0 lacks: Rust's std on
 * Windows imports ProcessPrng from it for random hash seeds. Forwards to RtlGenRandom
 * (advapi32's SystemFunction036). Used only to run the tests under Wine; never packed.
 */
#include <windows.h>

BOOLEAN WINAPI SystemFunction036(PVOID buffer, ULONG length);

__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T length) {
    while (length > 0) {
        ULONG chunk = length > 0x7fffffff ? 0x7fffffff : (ULONG)length;
        if (!SystemFunction036(data, chunk)) return FALSE;
        data += chunk;
        length -= chunk;
    }
    return TRUE;
}
