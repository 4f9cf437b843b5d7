// Text that comes from users: UTF-8 checks and safe echoing in error messages.
//
// Studies, results and reports are UTF-8 JSON; a byte string that is not UTF-8 (a --set
// value, a CSV cell, a file name) must be refused with the place it came from instead of
// reaching the JSON writer, which would throw deep inside a run. Bad values are echoed in
// messages cut to about 80 characters, so that a 1 MB value makes a one-line error.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace verstak {

/// Strict UTF-8 (RFC 3629): no overlong forms, no surrogates, nothing above U+10FFFF.
bool isValidUtf8(std::string_view text);
/// Offset of the first byte that is not part of valid UTF-8, or text.size() if valid.
std::size_t firstInvalidUtf8(std::string_view text);
/// Throws InputError(where, "not UTF-8 text (byte N is 0xXX) ...") unless text is valid UTF-8.
void requireUtf8(std::string_view text, const std::string& where);
/// Text for an error message: valid UTF-8 (invalid bytes as U+FFFD), control characters
/// escaped (\n, \t, \xNN) so that the message stays on one line, and at most `max`
/// characters, the rest replaced by "… (N bytes)".
std::string clipForMessage(std::string_view text, std::size_t max = 80);
/// An error message with every quoted value in it ('…' or "…", opened after a space or
/// bracket and closed before one) longer than `max` characters cut by clipForMessage(),
/// and the whole message cut to ~1000 characters and made valid UTF-8. InputError applies
/// it, so no message echoes a whole 1 MB value or raw bytes, whoever composed it.
std::string clipQuotedValues(std::string_view message, std::size_t max = 80);
/// `text` with every byte that is not part of valid UTF-8 replaced by U+FFFD (for names
/// shown to the user, e.g. a file name in a result).
std::string toValidUtf8(std::string_view text);
/// Bytes read as ISO 8859-1 (every byte is a character), as UTF-8.
std::string latin1ToUtf8(std::string_view text);

} // namespace verstak
