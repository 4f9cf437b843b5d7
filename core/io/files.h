// Reading user files safely: by the bytes of the name as given (a name need not be
// UTF-8), regular files only (a directory, /dev/zero or a FIFO is refused at once instead
// of hanging or reading until memory runs out) and never more than a stated size.
//
//   const std::string text = readInputFile(path, kMaxDataFileBytes, "spectrum");
//   // "lamp.csv: the spectrum is 3.1 GB, more than the 256 MiB this program reads"
#pragma once

#include <cstdint>
#include <string>

namespace verstak {

/// Largest study file (JSON) read; studies are a few kB, with embedded data a few MB.
inline constexpr std::uint64_t kMaxStudyBytes = 16ull << 20;
/// Largest data file (spectrum, measured angles, logs) read whole into memory.
inline constexpr std::uint64_t kMaxDataFileBytes = 256ull << 20;

/// The whole content of the regular file `path` (opened by these exact bytes). Throws
/// InputError(path, ...) naming `what` ("study", "spectrum") when the file is missing,
/// unreadable, not a regular file, or larger than maxBytes.
std::string readInputFile(const std::string& path, std::uint64_t maxBytes, const std::string& what);

/// "3.1 GB", "256 MiB"-style size for messages.
std::string formatBytes(double bytes);

} // namespace verstak
