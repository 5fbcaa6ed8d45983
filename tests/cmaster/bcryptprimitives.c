/* Test-environment stand-in for Windows' bcryptprimitives.dll, which Wine 8 does not provide.
 * Rust's standard library on Windows imports ProcessPrng from it (the random keys of HashMap);
 * the shipped FMU DLL keeps that import unchanged. tests/python/test_win64.py builds this
 * stand-in next to the Windows test master only, so Wine's loader finds it there.
 * ProcessPrng fills the buffer with random bytes and always returns TRUE (as documented);
 * here the bytes come from RtlGenRandom (advapi32 SystemFunction036), which Wine has. */
#include <windows.h>

BOOLEAN WINAPI SystemFunction036(PVOID buffer, ULONG length);

__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T len) {
  while (len > 0) {
    ULONG chunk = len > 0x10000000 ? 0x10000000 : (ULONG)len;
    SystemFunction036(data, chunk);
    data += chunk;
    len -= chunk;
  }
  return TRUE;
}
