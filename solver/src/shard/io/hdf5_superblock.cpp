#include "shard/io/hdf5_superblock.hpp"

#include <array>
#include <cstring>
#include <fstream>
#include <system_error>

namespace shard::hdf5 {

namespace {

constexpr std::uint32_t rotate(std::uint32_t x, int k) {
  return (x << k) | (x >> (32 - k));
}

/// lookup3's mix of three words.
void mix(std::uint32_t& a, std::uint32_t& b, std::uint32_t& c) {
  a -= c, a ^= rotate(c, 4), c += b;
  b -= a, b ^= rotate(a, 6), a += c;
  c -= b, c ^= rotate(b, 8), b += a;
  a -= c, a ^= rotate(c, 16), c += b;
  b -= a, b ^= rotate(a, 19), a += c;
  c -= b, c ^= rotate(b, 4), b += a;
}

/// lookup3's final mix.
void final_mix(std::uint32_t& a, std::uint32_t& b, std::uint32_t& c) {
  c ^= b, c -= rotate(b, 14);
  a ^= c, a -= rotate(c, 11);
  b ^= a, b -= rotate(a, 25);
  c ^= b, c -= rotate(b, 16);
  a ^= c, a -= rotate(c, 4);
  b ^= a, b -= rotate(a, 14);
  c ^= b, c -= rotate(b, 24);
}

/// The little-endian 32-bit word of up to 4 bytes at p (the missing ones zero).
std::uint32_t word(const std::uint8_t* p, std::size_t count) {
  std::uint32_t w = 0;
  for (std::size_t k = 0; k < count && k < 4; ++k)
    w |= static_cast<std::uint32_t>(p[k]) << (8 * k);
  return w;
}

std::uint64_t little_endian_64(const std::uint8_t* p) {
  std::uint64_t v = 0;
  for (int k = 0; k < 8; ++k)
    v |= static_cast<std::uint64_t>(p[k]) << (8 * k);
  return v;
}

}  // namespace

std::uint32_t jenkins_lookup3(std::span<const std::uint8_t> bytes) {
  std::size_t length = bytes.size();
  std::uint32_t a = 0xdeadbeef + static_cast<std::uint32_t>(length);
  std::uint32_t b = a, c = a;
  const std::uint8_t* p = bytes.data();
  while (length > 12) {
    a += word(p, 4), b += word(p + 4, 4), c += word(p + 8, 4);
    mix(a, b, c);
    length -= 12, p += 12;
  }
  if (length == 0) return c;
  a += word(p, length);
  if (length > 4) b += word(p + 4, length - 4);
  if (length > 8) c += word(p + 8, length - 8);
  final_mix(a, b, c);
  return c;
}

namespace {

/// What is wrong with the superblock `block` (the first 48 bytes of the file at path, read from
/// `in`, signature checked) and the root header; empty when nothing.
std::string superblock_problem(std::ifstream& in, const std::array<std::uint8_t, 48>& block,
                               const std::filesystem::path& path) {
  const int version = block[8];
  if (version != 2 && version != 3)
    return "the superblock's version is " + std::to_string(version) +
           ", not the 2 this format is written in (damaged, or not written by this build)";
  if (block[9] != 8 || block[10] != 8) return "the superblock's offset or length size is not 8";
  std::uint32_t stored = 0;
  for (int k = 0; k < 4; ++k)
    stored |= static_cast<std::uint32_t>(block[44 + k]) << (8 * k);
  if (jenkins_lookup3(std::span(block.data(), 44)) != stored)
    return "the superblock's checksum does not match (damaged)";
  std::error_code error;
  const std::uintmax_t size = std::filesystem::file_size(path, error);
  const std::uint64_t root = little_endian_64(block.data() + 36);
  if (error || root > size || size - root < 4)
    return "the superblock's root group address is past the end of the file";
  std::array<char, 4> signature{};
  in.seekg(static_cast<std::streamoff>(root));
  if (!in.read(signature.data(), 4) || std::memcmp(signature.data(), "OHDR", 4) != 0)
    return "the root group has no version 2 object header (damaged)";
  return {};
}

/// What is wrong with a superblock of version 0 or 1 (`block`, signature checked): its version
/// bytes (free-space storage, root group symbol table entry, shared header message format) and
/// the reserved byte after them must be 0, and the sizes of offsets and lengths 2, 4 or 8.
std::string older_superblock_problem(const std::array<std::uint8_t, 48>& block) {
  if (block[9] != 0 || block[10] != 0 || block[11] != 0 || block[12] != 0)
    return "the superblock's version is " + std::to_string(block[8]) +
           ", but its bytes 9 to 12 are not the zeros of that format (" + std::to_string(block[9]) +
           ", " + std::to_string(block[10]) + ", " + std::to_string(block[11]) + ", " +
           std::to_string(block[12]) + "): a damaged version byte";
  const auto size = [](int bytes) { return bytes == 2 || bytes == 4 || bytes == 8; };
  if (!size(block[13]) || !size(block[14]))
    return "the superblock's offset or length size is not 2, 4 or 8 (damaged)";
  return {};
}

}  // namespace

SuperblockCheck check_superblock(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::array<std::uint8_t, 48> block{};
  static constexpr std::uint8_t kSignature[8] = {0x89, 'H', 'D', 'F', '\r', '\n', 0x1a, '\n'};
  if (!in.read(reinterpret_cast<char*>(block.data()), block.size()) ||
      std::memcmp(block.data(), kSignature, 8) != 0)
    return {};
  SuperblockCheck check{true, block[8], superblock_problem(in, block, path), {}};
  if (check.version == 0 || check.version == 1)
    check.older_format_problem = older_superblock_problem(block);
  return check;
}

}  // namespace shard::hdf5
