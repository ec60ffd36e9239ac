// The appended binary data of a VTK XML file, zlib-compressed: the format of VTK's
// vtkXMLWriter with SetDataModeToAppended(), header_type="UInt64" and
// compressor="vtkZLibDataCompressor", which ParaView and VTK's readers open. Each array is
// cut into blocks of kVtkBlockBytes, each block deflated on its own; in the data it is a
// header of UInt64 words (number of blocks, block size, size of a partial last block or 0,
// then the compressed size of each block) followed by the compressed blocks. A DataArray
// tag names its array by the offset of its header from the start of the data. Every
// number is little-endian (the file says byte_order="LittleEndian").
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace granpipe {

/// Uncompressed bytes per block, VTK's own default.
inline constexpr std::size_t kVtkBlockBytes = 32768;

/// Appends `bytes` low bytes of `bits` to `out`, least significant first.
void append_little_endian(std::string& out, std::uint64_t bits, std::size_t bytes);

/// One array's values as VTK stores them, little-endian.
void append_float64(std::string& out, double value);
void append_int64(std::string& out, std::int64_t value);
void append_int32(std::string& out, std::int32_t value);

/// The `_`-prefixed content of <AppendedData encoding="raw">, built array by array.
class VtkAppendedData {
  public:
    /// Compresses one array's raw bytes and appends it; returns its offset, the value of
    /// the DataArray's `offset` attribute. Throws std::runtime_error if zlib fails.
    std::uint64_t append(std::string_view raw_bytes);

    /// Everything appended so far (headers and compressed blocks).
    const std::string& bytes() const { return bytes_; }

  private:
    std::string bytes_;
    std::string block_;  // scratch: one compressed block
};

}  // namespace granpipe
