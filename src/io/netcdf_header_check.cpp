// A bounds check of a netCDF classic header (CDF-1, CDF-2 and CDF-5) before the netCDF-C library
// parses it: the library allocates what the header's counts say (a count of 10^9 variables in a
// 2 kB file asks for 8 GB), found by fuzzing. Every count must fit in the bytes that follow it.
// Format: "NetCDF Classic and 64-bit Offset Format" and "CDF-5" specifications (Unidata): all
// integers big-endian, names and values padded to 4 bytes.
#include "netcdf_header_check.hpp"

#include <fmt/format.h>

#include <array>
#include <cstdint>
#include <fstream>

#include "seastrip/core/error.hpp"

namespace seastrip::io::detail {
namespace {

constexpr std::uint32_t tag_absent = 0x00, tag_dimension = 0x0A, tag_variable = 0x0B, tag_attribute = 0x0C;

class HeaderCursor {
 public:
  HeaderCursor(const std::filesystem::path& file, std::uint64_t size, bool wide)
      : stream_(file, std::ios::binary), source_(file.string()), size_(size), wide_(wide) {}

  std::uint64_t position() const { return position_; }
  bool wide() const { return wide_; }

  std::uint64_t integer(int bytes) {
    require(static_cast<std::uint64_t>(bytes), "an integer");
    std::array<unsigned char, 8> raw{};
    stream_.read(reinterpret_cast<char*>(raw.data()), bytes);
    position_ += static_cast<std::uint64_t>(bytes);
    std::uint64_t value = 0;
    for (int i = 0; i < bytes; ++i) value = (value << 8) | raw[static_cast<std::size_t>(i)];
    return value;
  }
  std::uint64_t count() { return integer(wide_ ? 8 : 4); }
  /// A count of elements of at least `element_bytes` each, checked against the bytes left.
  std::uint64_t bounded_count(std::uint64_t element_bytes, const char* what) {
    const std::uint64_t at = position_;
    const std::uint64_t n = count();
    if (element_bytes > 0 && n > (size_ - position_) / element_bytes) fail(at, fmt::format("{} count {} exceeds the file", what, n));
    return n;
  }
  void skip(std::uint64_t bytes, const char* what) {
    require(bytes, what);
    stream_.seekg(static_cast<std::streamoff>(position_ + bytes));
    position_ += bytes;
  }
  void skip_padded(std::uint64_t bytes, const char* what) { skip((bytes + 3) / 4 * 4, what); }
  [[noreturn]] void fail(std::uint64_t at, const std::string& rule) const {
    throw InputError({{source_, 0, "", "", fmt::format("not a valid netCDF classic header at byte {}: {}", at, rule)}});
  }

 private:
  void require(std::uint64_t bytes, const char* what) {
    if (bytes > size_ - position_ || !stream_) fail(position_, fmt::format("{} runs past the end of the file", what));
  }
  std::ifstream stream_;
  std::string source_;
  std::uint64_t position_ = 0, size_ = 0;
  bool wide_ = false;
};

std::uint64_t value_bytes(std::uint64_t type, HeaderCursor& cursor, std::uint64_t at) {
  switch (type) {
    case 1: case 2: case 7: return 1;   // byte, char, ubyte
    case 3: case 8: return 2;           // short, ushort
    case 4: case 5: case 9: return 4;   // int, float, uint
    case 6: case 10: case 11: return 8; // double, int64, uint64
    default: cursor.fail(at, fmt::format("unknown value type {}", type));
  }
}

void skip_name(HeaderCursor& cursor) { cursor.skip_padded(cursor.bounded_count(1, "name length"), "a name"); }

// A list's tag and count: ABSENT (0, 0) or `expected_tag` with a count of elements of at least
// `element_bytes`.
std::uint64_t list_count(HeaderCursor& cursor, std::uint32_t expected_tag, std::uint64_t element_bytes, const char* what) {
  const std::uint64_t at = cursor.position();
  const auto tag = static_cast<std::uint32_t>(cursor.integer(4));
  const std::uint64_t n = cursor.bounded_count(element_bytes, what);
  if (tag == tag_absent && n == 0) return 0;
  if (tag != expected_tag) cursor.fail(at, fmt::format("expected the {} list", what));
  return n;
}

void skip_attributes(HeaderCursor& cursor) {
  const std::uint64_t n = list_count(cursor, tag_attribute, 12, "attribute");
  for (std::uint64_t i = 0; i < n; ++i) {
    skip_name(cursor);
    const std::uint64_t at = cursor.position();
    const std::uint64_t bytes = value_bytes(cursor.integer(4), cursor, at);
    cursor.skip_padded(cursor.bounded_count(bytes, "attribute value") * bytes, "attribute values");
  }
}

}  // namespace

bool check_netcdf_classic_header(const std::filesystem::path& file, std::uint64_t size) {
  std::array<char, 4> magic{};
  std::ifstream(file, std::ios::binary).read(magic.data(), magic.size());
  if (magic[0] != 'C' || magic[1] != 'D' || magic[2] != 'F') return false;  // HDF5 (netCDF-4) or not netCDF: the library decides
  const int version = magic[3];
  if (version != 1 && version != 2 && version != 5) return false;
  HeaderCursor cursor(file, size, version == 5);
  cursor.skip(4, "the magic number");
  (void)cursor.count();  // numrecs
  const std::uint64_t dimensions = list_count(cursor, tag_dimension, 8, "dimension");
  for (std::uint64_t i = 0; i < dimensions; ++i) {
    skip_name(cursor);
    (void)cursor.count();
  }
  skip_attributes(cursor);
  const std::uint64_t variables = list_count(cursor, tag_variable, 24, "variable");
  for (std::uint64_t i = 0; i < variables; ++i) {
    skip_name(cursor);
    const std::uint64_t rank = cursor.bounded_count(cursor.wide() ? 8 : 4, "dimension id");
    for (std::uint64_t d = 0; d < rank; ++d) {
      const std::uint64_t at = cursor.position();
      if (cursor.count() >= dimensions) cursor.fail(at, "a variable refers to a dimension that does not exist");
    }
    skip_attributes(cursor);
    const std::uint64_t at = cursor.position();
    (void)value_bytes(cursor.integer(4), cursor, at);
    (void)cursor.count();                    // vsize
    cursor.skip(version == 1 ? 4 : 8, "a variable's offset");
  }
  return true;
}

}  // namespace seastrip::io::detail
