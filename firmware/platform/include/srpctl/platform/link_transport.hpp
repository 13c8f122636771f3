// The byte channel of the HIL link (docs/protocol.md), separate from the text console: on Linux the
// process's stdin and stdout (raw read(2)/write(2): binary, no stdio buffering), on the MPS2 boards the
// CMSDK APB UART0, polled. Dependency-free; no heap.
#pragma once

#include <cstddef>
#include <cstdint>

namespace srpctl::platform {

/// Prepares the channel (bare metal: baud divider, transmitter and receiver enabled).
void link_open() noexcept;

/// No deadline for link_read: wait as long as it takes.
inline constexpr std::uint64_t kNoDeadline = ~std::uint64_t{0};

/// Waits for at least one byte until the board's clock reaches `until` (board.hpp clock_ticks) and returns up to
/// `capacity` of those available: the number read, 0 when the deadline came first, -1 at the end of the input
/// (Linux: the host closed the pipe) or on error. capacity >= 1.
long link_read(std::uint8_t* buffer, std::size_t capacity, std::uint64_t until = kNoDeadline) noexcept;

/// Writes all `length` bytes; false when the channel is gone.
bool link_write(const std::uint8_t* data, std::size_t length) noexcept;

}  // namespace srpctl::platform
