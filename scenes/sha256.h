#pragma once
// SHA-256 of a byte string, for recording exactly which scenario a result came from.

#include <string>
#include <string_view>

namespace etasim {

/// Lower-case hex SHA-256 (FIPS 180-4) of `data`.
std::string Sha256Hex(std::string_view data);

}  // namespace etasim
