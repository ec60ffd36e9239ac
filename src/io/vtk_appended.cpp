#include "io/vtk_appended.hpp"

#include <zlib.h>

#include <bit>
#include <stdexcept>
#include <vector>

namespace granpipe {

namespace {

/// zlib's default: the file is written once and read often, and the level makes little
/// difference to the time of a frame against the run that produced it.
constexpr int kCompressionLevel = Z_DEFAULT_COMPRESSION;

}  // namespace

void append_little_endian(std::string& out, std::uint64_t bits, std::size_t bytes) {
    for (std::size_t i = 0; i < bytes; ++i) out += static_cast<char>((bits >> (8 * i)) & 0xffu);
}

void append_float64(std::string& out, double value) {
    append_little_endian(out, std::bit_cast<std::uint64_t>(value), 8);
}

void append_int64(std::string& out, std::int64_t value) {
    append_little_endian(out, static_cast<std::uint64_t>(value), 8);
}

void append_int32(std::string& out, std::int32_t value) {
    append_little_endian(out, static_cast<std::uint32_t>(value), 4);
}

std::uint64_t VtkAppendedData::append(std::string_view raw) {
    const std::uint64_t offset = bytes_.size();
    const std::size_t blocks = (raw.size() + kVtkBlockBytes - 1) / kVtkBlockBytes;
    const std::size_t last = raw.size() % kVtkBlockBytes;  // 0: the last block is full
    std::vector<std::uint64_t> compressed_sizes;
    compressed_sizes.reserve(blocks);
    std::string data;
    for (std::size_t b = 0; b < blocks; ++b) {
        const std::string_view block = raw.substr(b * kVtkBlockBytes, kVtkBlockBytes);
        uLongf size = compressBound(static_cast<uLong>(block.size()));
        block_.resize(size);
        const int status = compress2(reinterpret_cast<Bytef*>(block_.data()), &size,
                                     reinterpret_cast<const Bytef*>(block.data()),
                                     static_cast<uLong>(block.size()), kCompressionLevel);
        if (status != Z_OK)
            throw std::runtime_error("zlib could not compress a VTK data block (status " +
                                     std::to_string(status) + ")");
        compressed_sizes.push_back(size);
        data.append(block_.data(), size);
    }
    append_little_endian(bytes_, blocks, 8);
    append_little_endian(bytes_, kVtkBlockBytes, 8);
    append_little_endian(bytes_, last, 8);
    for (const std::uint64_t size : compressed_sizes) append_little_endian(bytes_, size, 8);
    bytes_ += data;
    return offset;
}

}  // namespace granpipe
