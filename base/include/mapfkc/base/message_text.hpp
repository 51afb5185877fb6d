// Text from input, made safe to echo in a one-line message: control bytes and
// bytes that are not UTF-8 escaped (\n, \x1b, …), long text cut with "…".
// InputError runs every message through it, so no reader can print raw input.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace mapfkc {

/// `text` with control bytes (below 0x20, 0x7f) and invalid UTF-8 written as
/// escapes, and cut to about `max_bytes` bytes with "…" at the end.
std::string printable(std::string_view text, std::size_t max_bytes = 120);

/// printable(text) in single quotes: 'map.json'.
std::string quoted_for_message(std::string_view text, std::size_t max_bytes = 120);

/// `value` for a message: six significant digits unless asked for more
/// (options and bench settings show ten, so that 0.1234567 reads back as
/// given), short whatever its magnitude ("2.5", "1e+300", never 300 digits):
/// significant_digits(value, digits).
std::string message_number(double value, int digits = 6);

/// True when `text` is valid UTF-8 (JSON text must be).
bool is_valid_utf8(std::string_view text);

/// The length of the UTF-8 sequence at text[i], or 0 when the bytes there
/// are not one (a stray continuation byte, an overlong or cut sequence).
std::size_t utf8_length(std::string_view text, std::size_t i);

/// `text` for HTML or XML content and double-quoted attributes: &, <, >, "
/// and ' as entities; tab and newline kept; other control bytes, bytes that
/// are not UTF-8 and the non-characters U+FFFE/U+FFFF (which XML excludes)
/// shown visibly ("\x07", "\xFF", "\uFFFE"), so the result is always valid
/// UTF-8 and no input can ring a bell or start an escape sequence.
std::string markup_text(std::string_view text);

}  // namespace mapfkc
