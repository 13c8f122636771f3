// The console of a bare-metal flight image (the HIL peer), shared by the boards' flight runtimes (arm-m,
// leon3): it drops its text, since the UART is the link and a flight image has no other channel, and there is
// no input. Not a board (no board.cmake): each board.cmake lists it in SRPCTL_BOARD_FLIGHT_RUNTIME.
#include <cstddef>

#include "srpctl/platform/console.hpp"

namespace srpctl::platform {

void console_write(const char*, std::size_t) noexcept {}

bool input_open(int, char**) noexcept { return false; }

const char* input_argument() noexcept { return nullptr; }

long input_read(char*, std::size_t) noexcept { return -1; }

}  // namespace srpctl::platform
