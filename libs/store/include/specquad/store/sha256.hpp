#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace specquad::store {

/// SHA-256 of a file's bytes as 64 lowercase hex digits (OpenSSL libcrypto).
/// Throws InvalidInput if the file cannot be read.
std::string sha256_file(const std::filesystem::path& file);
/// SHA-256 of a byte buffer as 64 lowercase hex digits.
std::string sha256_bytes(const void* data, std::size_t size);
/// SHA-256 of two byte buffers one after the other (as if concatenated).
std::string sha256_bytes(const void* first, std::size_t first_size, const void* second,
                         std::size_t second_size);

}  // namespace specquad::store
