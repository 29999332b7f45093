#include "specquad/store/sha256.hpp"

#include <openssl/evp.h>

#include <cstdio>
#include <memory>

#include "specquad/core/errors.hpp"

namespace specquad::store {
namespace {

using DigestContext = std::unique_ptr<EVP_MD_CTX, decltype(&EVP_MD_CTX_free)>;

DigestContext new_sha256_context() {
  DigestContext ctx(EVP_MD_CTX_new(), &EVP_MD_CTX_free);
  if (!ctx || EVP_DigestInit_ex(ctx.get(), EVP_sha256(), nullptr) != 1)
    throw std::runtime_error("OpenSSL: cannot initialise SHA-256");
  return ctx;
}

std::string finish_hex(EVP_MD_CTX* ctx) {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  if (EVP_DigestFinal_ex(ctx, digest, &length) != 1)
    throw std::runtime_error("OpenSSL: SHA-256 failed");
  static const char* hex = "0123456789abcdef";
  std::string out;
  out.reserve(2 * length);
  for (unsigned int i = 0; i < length; ++i) {
    out += hex[digest[i] >> 4];
    out += hex[digest[i] & 0xf];
  }
  return out;
}

}  // namespace

std::string sha256_bytes(const void* data, std::size_t size) {
  return sha256_bytes(data, size, nullptr, 0);
}

std::string sha256_bytes(const void* first, std::size_t first_size, const void* second,
                         std::size_t second_size) {
  DigestContext ctx = new_sha256_context();
  if (EVP_DigestUpdate(ctx.get(), first, first_size) != 1 ||
      EVP_DigestUpdate(ctx.get(), second, second_size) != 1)
    throw std::runtime_error("OpenSSL: SHA-256 failed");
  return finish_hex(ctx.get());
}

std::string sha256_file(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw InvalidInput(file.string() + ": no such file");
  std::unique_ptr<std::FILE, decltype(&std::fclose)> in(std::fopen(file.c_str(), "rb"),
                                                        &std::fclose);
  if (!in) throw InvalidInput(file.string() + ": cannot open for reading");
  DigestContext ctx = new_sha256_context();
  std::vector<unsigned char> chunk(1 << 20);
  while (true) {
    const std::size_t n = std::fread(chunk.data(), 1, chunk.size(), in.get());
    if (n > 0 && EVP_DigestUpdate(ctx.get(), chunk.data(), n) != 1)
      throw std::runtime_error("OpenSSL: SHA-256 failed");
    if (n < chunk.size()) break;
  }
  if (std::ferror(in.get())) throw InvalidInput(file.string() + ": read failed");
  return finish_hex(ctx.get());
}

}  // namespace specquad::store
