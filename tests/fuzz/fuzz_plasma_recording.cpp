// Fuzz target: an HDF5 recording of the Plasma channel (the bytes are written to a file,
// since HDF5 opens files) through the reader: header, attributes, /signal, /records and
// /events. Truncated files, wrong formats, dtypes and attributes must be InputErrors.
// libhdf5 itself is not hardened against crafted files; what this guards is our reader.
#include "fuzz_common.h"

#include "plasma/recording.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <vector>

#include <unistd.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    static const std::string path =
        (std::filesystem::temp_directory_path() / ("verstak_fuzz_recording_" + std::to_string(::getpid()) + ".h5")).string();
    {
        std::ofstream out(path, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
    }
    fuzz::refusingBadInput([&] {
        const verstak::plasma::Recording recording(path);
        // Read at most a million samples in blocks, as the replay source does.
        std::vector<std::int32_t> block(1 << 16);
        for (std::uint64_t at = 0; at < recording.samples() && at < (1u << 20); at += block.size())
            if (recording.read(at, block.size(), block.data()) == 0)
                break;
        (void)recording.records();
        (void)recording.events();
    });
    std::remove(path.c_str());
    return 0;
}
