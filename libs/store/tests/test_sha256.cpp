// SHA-256 known answers (FIPS 180-2 examples) for buffers and for files read in chunks.

#include <catch2/catch.hpp>

#include "specquad/core/errors.hpp"
#include "specquad/store/sha256.hpp"
#include "specquad/testing/testing.hpp"

using namespace specquad;
using namespace specquad::store;

TEST_CASE("sha256 of buffers matches the FIPS 180-2 examples", "[sha256]") {
  CHECK(sha256_bytes("abc", 3) ==
        "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  CHECK(sha256_bytes("", 0) == "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  const std::string two_blocks = "abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq";
  CHECK(sha256_bytes(two_blocks.data(), two_blocks.size()) ==
        "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
}

TEST_CASE("sha256 of a file larger than one read chunk", "[sha256]") {
  testing::ScratchDir dir("sha");
  const std::string million_a(1000000, 'a');
  testing::write_text(dir / "a.txt", million_a);
  CHECK(sha256_file(dir / "a.txt") ==
        "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
  std::string big;
  for (int i = 0; i < 3 * 1024 * 1024 + 17; ++i) big += static_cast<char>(i * 31 % 256);
  testing::write_text(dir / "big.bin", big);
  CHECK(sha256_file(dir / "big.bin") == sha256_bytes(big.data(), big.size()));
  CHECK_THROWS_AS(sha256_file(dir / "missing.bin"), InvalidInput);
}
