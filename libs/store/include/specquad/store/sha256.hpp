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

}  // namespace specquad::store
