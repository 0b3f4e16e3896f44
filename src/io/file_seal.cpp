// io/file_seal: see file_seal.hpp.
#include "io/file_seal.hpp"

#include <zlib.h>

#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <vector>

#include "core/error.hpp"

namespace tumble::io {
namespace {

constexpr char magic[] = "tumble sealed hdf5 1\n";
constexpr unsigned char hdf5_signature[8] = {0x89, 'H', 'D', 'F', '\r', '\n', 0x1a, '\n'};

using FilePtr = std::unique_ptr<std::FILE, int (*)(std::FILE*)>;

// CRC-32 of everything from `offset` to the end; `bytes` gets the file length.
bool crc_from(std::FILE* f, long offset, unsigned long& crc, unsigned long long& bytes) {
  if (std::fseek(f, offset, SEEK_SET) != 0) return false;
  std::vector<unsigned char> buffer(1 << 20);
  crc = crc32(0L, Z_NULL, 0);
  bytes = static_cast<unsigned long long>(offset);
  for (;;) {
    const std::size_t got = std::fread(buffer.data(), 1, buffer.size(), f);
    if (got > 0) crc = crc32(crc, buffer.data(), static_cast<uInt>(got));
    bytes += got;
    if (got < buffer.size()) return std::ferror(f) == 0;
  }
}

}  // namespace

void seal_file(const std::string& path) {
  FilePtr f(std::fopen(path.c_str(), "r+b"), std::fclose);
  if (!f) throw OutputError("cannot open " + path + " to seal it");
  unsigned long crc = 0;
  unsigned long long bytes = 0;
  if (!crc_from(f.get(), seal_block_bytes, crc, bytes)) throw OutputError("cannot read " + path + " to seal it");
  char block[seal_block_bytes] = {};
  std::snprintf(block, sizeof block, "%scrc32 %08lx\nbytes %llu\n", magic, crc, bytes);
  if (std::fseek(f.get(), 0, SEEK_SET) != 0 || std::fwrite(block, 1, sizeof block, f.get()) != sizeof block ||
      std::fflush(f.get()) != 0)
    throw OutputError("cannot write the seal of " + path + " (disk full?)");
  std::FILE* raw = f.release();
  if (std::fclose(raw) != 0) throw OutputError("cannot write the seal of " + path + " (disk full?)");
}

SealState check_seal(const std::string& path, const std::string& label) {
  FilePtr f(std::fopen(path.c_str(), "rb"), std::fclose);
  if (!f) throw std::runtime_error(label + ": cannot open");
  unsigned char block[seal_block_bytes] = {};
  const std::size_t got = std::fread(block, 1, sizeof block, f.get());
  if (got >= sizeof hdf5_signature && std::memcmp(block, hdf5_signature, sizeof hdf5_signature) == 0)
    return SealState::unsealed;
  const std::size_t magic_length = sizeof magic - 1;
  if (got < sizeof block || std::memcmp(block, magic, magic_length) != 0)
    throw std::runtime_error(label + ": cannot open (not an HDF5 file, or tumble's seal in its first bytes is damaged)");
  // The seal's two numbers, read from a copy that is surely terminated.
  char text[seal_block_bytes + 1] = {};
  std::memcpy(text, block, sizeof block);
  unsigned long crc_sealed = 0;
  unsigned long long bytes_sealed = 0;
  char tail = 0;
  if (std::sscanf(text + magic_length, "crc32 %8lx\nbytes %20llu%c", &crc_sealed, &bytes_sealed, &tail) != 3 ||
      tail != '\n')
    throw std::runtime_error(label + ": tumble's seal in the first bytes is damaged");
  unsigned long crc = 0;
  unsigned long long bytes = 0;
  if (!crc_from(f.get(), seal_block_bytes, crc, bytes)) throw std::runtime_error(label + ": cannot read the file");
  if (bytes != bytes_sealed)
    throw std::runtime_error(label + ": the file has " + std::to_string(bytes) + " bytes, it was written with " +
                             std::to_string(bytes_sealed) + " (truncated or damaged)");
  if (crc != crc_sealed) {
    char detail[96];
    std::snprintf(detail, sizeof detail, "CRC-32 %08lx, written with %08lx", crc, crc_sealed);
    throw std::runtime_error(label + ": the content does not match its checksum (" + detail + "; damaged)");
  }
  return SealState::sealed;
}

}  // namespace tumble::io
