#include "pipeline/files/sha256.hpp"

#include <array>
#include <cstddef>
#include <cstdint>

namespace cvs {
namespace {

using Word = std::uint32_t;
using HashState = std::array<Word, 8>;

constexpr std::size_t block_size = 64;

// First 32 bits of the fractional parts of the cube roots of the first 64 primes (FIPS 180-4 4.2.2).
constexpr std::array<Word, 64> round_constants = {
    0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4, 0xab1c5ed5,
    0xd807aa98, 0x12835b01, 0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe, 0x9bdc06a7, 0xc19bf174,
    0xe49b69c1, 0xefbe4786, 0x0fc19dc6, 0x240ca1cc, 0x2de92c6f, 0x4a7484aa, 0x5cb0a9dc, 0x76f988da,
    0x983e5152, 0xa831c66d, 0xb00327c8, 0xbf597fc7, 0xc6e00bf3, 0xd5a79147, 0x06ca6351, 0x14292967,
    0x27b70a85, 0x2e1b2138, 0x4d2c6dfc, 0x53380d13, 0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85,
    0xa2bfe8a1, 0xa81a664b, 0xc24b8b70, 0xc76c51a3, 0xd192e819, 0xd6990624, 0xf40e3585, 0x106aa070,
    0x19a4c116, 0x1e376c08, 0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a, 0x5b9cca4f, 0x682e6ff3,
    0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208, 0x90befffa, 0xa4506ceb, 0xbef9a3f7, 0xc67178f2};

// First 32 bits of the fractional parts of the square roots of the first 8 primes (5.3.3).
constexpr HashState initial_hash = {0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a,
                                    0x510e527f, 0x9b05688c, 0x1f83d9ab, 0x5be0cd19};

constexpr Word rotate_right(Word value, int bits) { return (value >> bits) | (value << (32 - bits)); }

// One application of the compression function to a 64-byte block (6.2.2).
void compress_block(HashState& hash, const unsigned char* block) {
  std::array<Word, 64> schedule{};
  for (std::size_t t = 0; t < 16; ++t)
    schedule[t] = (Word{block[4 * t]} << 24) | (Word{block[4 * t + 1]} << 16) |
                  (Word{block[4 * t + 2]} << 8) | Word{block[4 * t + 3]};
  for (std::size_t t = 16; t < 64; ++t) {
    const Word sigma0 = rotate_right(schedule[t - 15], 7) ^ rotate_right(schedule[t - 15], 18) ^
                        (schedule[t - 15] >> 3);
    const Word sigma1 = rotate_right(schedule[t - 2], 17) ^ rotate_right(schedule[t - 2], 19) ^
                        (schedule[t - 2] >> 10);
    schedule[t] = schedule[t - 16] + sigma0 + schedule[t - 7] + sigma1;
  }

  Word a = hash[0], b = hash[1], c = hash[2], d = hash[3];
  Word e = hash[4], f = hash[5], g = hash[6], h = hash[7];
  for (std::size_t t = 0; t < 64; ++t) {
    const Word big_sigma1 = rotate_right(e, 6) ^ rotate_right(e, 11) ^ rotate_right(e, 25);
    const Word choose = (e & f) ^ (~e & g);
    const Word temporary1 = h + big_sigma1 + choose + round_constants[t] + schedule[t];
    const Word big_sigma0 = rotate_right(a, 2) ^ rotate_right(a, 13) ^ rotate_right(a, 22);
    const Word majority = (a & b) ^ (a & c) ^ (b & c);
    const Word temporary2 = big_sigma0 + majority;
    h = g;
    g = f;
    f = e;
    e = d + temporary1;
    d = c;
    c = b;
    b = a;
    a = temporary1 + temporary2;
  }
  hash[0] += a; hash[1] += b; hash[2] += c; hash[3] += d;
  hash[4] += e; hash[5] += f; hash[6] += g; hash[7] += h;
}

} // namespace

std::string sha256_hex(std::string_view bytes) {
  HashState hash = initial_hash;
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  const std::size_t size = bytes.size();

  // Whole blocks straight from the input.
  std::size_t offset = 0;
  for (; offset + block_size <= size; offset += block_size) compress_block(hash, data + offset);

  // Padding (5.1.1): the rest, a 1 bit, zeros, and the message length in bits as 64-bit big endian.
  std::array<unsigned char, 2 * block_size> tail{};
  const std::size_t remaining = size - offset;
  for (std::size_t i = 0; i < remaining; ++i) tail[i] = data[offset + i];
  tail[remaining] = 0x80;
  const std::size_t tail_size = remaining + 1 + 8 <= block_size ? block_size : 2 * block_size;
  const std::uint64_t bit_length = static_cast<std::uint64_t>(size) * 8;
  for (std::size_t i = 0; i < 8; ++i)
    tail[tail_size - 1 - i] = static_cast<unsigned char>(bit_length >> (8 * i));
  for (std::size_t block = 0; block < tail_size; block += block_size) compress_block(hash, tail.data() + block);

  // Digest as big-endian words in hexadecimal.
  static constexpr char hex_digits[] = "0123456789abcdef";
  std::string digest;
  digest.reserve(64);
  for (const Word word : hash)
    for (int shift = 28; shift >= 0; shift -= 4) digest.push_back(hex_digits[(word >> shift) & 0xf]);
  return digest;
}

} // namespace cvs
