#pragma once
// Text helpers shared by the HTML pages etasim writes (trial report, encoding comparison).
#include <string>
#include <string_view>

namespace etasim {

/// printf into a std::string, any length.
__attribute__((format(printf, 1, 2))) std::string Printf(const char* fmt, ...);

/// Text for HTML content and attribute values.
std::string Esc(std::string_view s);

/// A number for people; "–" when it is not finite.
std::string Fmt(double v, int decimals);

}  // namespace etasim
