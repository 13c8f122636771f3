/* The target program's console for C programs (console.hpp has the C++ interface): semihosting on bare
 * metal, stdout on Linux. Best effort: a target without a console drops the text. */
#ifndef SRPCTL_PLATFORM_CONSOLE_H
#define SRPCTL_PLATFORM_CONSOLE_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

void srpctl_console_write(const char* text, size_t length);

#ifdef __cplusplus
}
#endif

#endif /* SRPCTL_PLATFORM_CONSOLE_H */
