// io/file_seal: a whole-file checksum in the HDF5 user block of every file
// tumble reads back (checkpoints, settled beds, grid caches), checked before
// libhdf5 sees the file. Why: HDF5's own Fletcher-32 covers dataset chunks
// only, and libhdf5 1.10 can crash or corrupt memory on damaged metadata
// (tests/fuzz/checkpoint_reader_fuzz found a memcpy of overlapping ranges in
// H5HG_read and a malloc of 0xc6...a0 bytes in H5C_protect). A sealed file
// with any byte changed, missing or added is refused before it is parsed.
//
// Layout: the file is created with a 512-byte user block (HDF5 then starts
// its superblock at byte 512; h5py, ParaView and the HDF5 tools read it as
// usual). After HDF5 has closed the file, the user block is overwritten
// with the text
//   "tumble sealed hdf5 1\ncrc32 <8 hex digits>\nbytes <file length>\n"
// padded with zero bytes, the CRC-32 (zlib's) of bytes 512 to the end.
// A file that starts with HDF5's own signature has no seal (written before
// 2026-12-17, or by another program) and is read unchecked, as before.
#pragma once
#include <string>

namespace tumble::io {

constexpr unsigned seal_block_bytes = 512;  // the HDF5 user block (a power of two >= 512)

// Writes the seal of a closed HDF5 file created with a user block of
// seal_block_bytes. Throws OutputError naming the path when it cannot.
void seal_file(const std::string& path);

enum class SealState { sealed, unsealed };

// Checks the seal of `path` before HDF5 opens it: returns `sealed` when the
// seal matches, `unsealed` for a plain HDF5 file; throws std::runtime_error
// starting with `label` when the seal is damaged or does not match the
// content (length or CRC), or the file is neither.
SealState check_seal(const std::string& path, const std::string& label);

}  // namespace tumble::io
