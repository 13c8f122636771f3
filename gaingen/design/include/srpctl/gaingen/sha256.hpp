// SHA-256 (FIPS 180-4) of a byte string, as 64 lower-case hex digits: what `sha256sum` prints, so a
// user can match a generated header to the mission file it came from.
#pragma once

#include <string>
#include <string_view>

namespace srpctl::gaingen {

std::string sha256_hex(std::string_view bytes);

}  // namespace srpctl::gaingen
