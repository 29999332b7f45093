// .npy round trips for every dtype and shape, the exact header layout, and strict rejection.

#include <catch2/catch.hpp>

#include <cstdlib>
#include <string>

#include "specquad/store/npy.hpp"
#include "specquad/testing/testing.hpp"

using namespace specquad;
using namespace specquad::store;

namespace {

/// An array of `shape` whose element i is (i * 7 + 3) mod 251, cast to T (exact in every dtype).
template <class T>
NpyArray pattern_array(const std::vector<std::int64_t>& shape) {
  std::int64_t n = 1;
  for (auto d : shape) n *= d;
  std::vector<T> values(static_cast<std::size_t>(n));
  for (std::int64_t i = 0; i < n; ++i) values[i] = static_cast<T>((i * 7 + 3) % 251);
  return make_npy<T>(values.data(), shape);
}

template <class T>
void check_round_trip(const std::vector<std::int64_t>& shape, const testing::ScratchDir& dir) {
  const NpyArray a = pattern_array<T>(shape);
  const NpyArray b = parse_npy(serialise_npy(a), "memory");
  CHECK(b.dtype == a.dtype);
  CHECK(b.shape == a.shape);
  CHECK(b.data == a.data);
  const auto file =
      dir / ("a_" + dtype_name(a.dtype) + "_" + std::to_string(shape.size()) + ".npy");
  write_npy(file, a);
  const NpyArray c = read_npy(file);
  CHECK(c.dtype == a.dtype);
  CHECK(c.shape == a.shape);
  CHECK(c.data == a.data);
}

std::vector<std::uint8_t> bytes_of(const std::string& s) {
  return {s.begin(), s.end()};
}

/// A hand-made .npy: magic, version 1.0, the given header text (padded by the caller), data bytes.
std::vector<std::uint8_t> handmade(const std::string& header, const std::string& data,
                                   int major = 1) {
  std::string out = "\x93NUMPY";
  out += static_cast<char>(major);
  out += '\0';
  const std::size_t n = header.size();
  out += static_cast<char>(n & 0xff);
  out += static_cast<char>((n >> 8) & 0xff);
  if (major >= 2) out += std::string(2, '\0');
  return bytes_of(out + header + data);
}

std::string message_of(const std::vector<std::uint8_t>& bytes) {
  try {
    parse_npy(bytes, "bad.npy");
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("npy round trip of every dtype and shape", "[npy]") {
  testing::ScratchDir dir("npy");
  const std::vector<std::vector<std::int64_t>> shapes = {{}, {0}, {5}, {3, 4}, {2, 3, 4}, {0, 3}};
  for (const auto& shape : shapes) {
    check_round_trip<double>(shape, dir);
    check_round_trip<float>(shape, dir);
    check_round_trip<std::int32_t>(shape, dir);
    check_round_trip<std::int64_t>(shape, dir);
    check_round_trip<std::uint8_t>(shape, dir);
    check_round_trip<std::uint32_t>(shape, dir);
  }
}

TEST_CASE("npy header follows the format 1.0 layout numpy writes", "[npy]") {
  const std::vector<std::int32_t> v = {10, 20, 30};
  const auto bytes = serialise_npy(vector_to_npy(v));
  REQUIRE(bytes.size() == 128 + 12);
  CHECK(std::string(bytes.begin(), bytes.begin() + 6) == "\x93NUMPY");
  CHECK(bytes[6] == 1);
  CHECK(bytes[7] == 0);
  const std::size_t header_len = bytes[8] | (bytes[9] << 8);
  CHECK(header_len == 118);
  const std::string header(bytes.begin() + 10, bytes.begin() + 10 + header_len);
  const std::string dict = "{'descr': '<i4', 'fortran_order': False, 'shape': (3,), }";
  CHECK(header.substr(0, dict.size()) == dict);
  CHECK(header.back() == '\n');
  CHECK(header.find_first_not_of(' ', dict.size()) == header.size() - 1);
  CHECK(bytes[128] == 10);  // little-endian int32 10
  CHECK(bytes[129] == 0);

  const auto scalar = serialise_npy(make_npy<double>(std::vector<double>{2.5}.data(), {}));
  const std::string s(scalar.begin() + 10, scalar.begin() + 64);
  CHECK(s.find("'descr': '<f8'") != std::string::npos);
  CHECK(s.find("'shape': ()") != std::string::npos);
  const auto u8 = serialise_npy(vector_to_npy(std::vector<std::uint8_t>{1}));
  CHECK(std::string(u8.begin(), u8.end()).find("'descr': '|u1'") != std::string::npos);
  const auto m = serialise_npy(pattern_array<float>({2, 3, 4}));
  CHECK(std::string(m.begin(), m.end()).find("'shape': (2, 3, 4), }") != std::string::npos);
  CHECK((m.size() - 2 * 3 * 4 * 4) % 64 == 0);
}

TEST_CASE("npy reads headers numpy may write: other key order, version 2.0", "[npy]") {
  const std::string data("\x01\x00\x00\x00\x02\x00\x00\x00", 8);
  std::string header = "{'fortran_order': False, 'shape': (2,), 'descr': '<u4'}";
  header += std::string(118 - header.size() - 1, ' ') + "\n";
  const NpyArray a = parse_npy(handmade(header, data), "x.npy");
  CHECK(a.dtype == DType::UInt32);
  REQUIRE(a.shape == std::vector<std::int64_t>{2});
  CHECK(a.as<std::uint32_t>()[1] == 2);

  std::string h2 = "{'descr': '<i8', 'fortran_order': False, 'shape': (1, 1), }";
  h2 += std::string(116 - h2.size() - 1, ' ') + "\n";
  const NpyArray b = parse_npy(handmade(h2, std::string("\x07\0\0\0\0\0\0\0", 8), 2), "y.npy");
  CHECK(b.dtype == DType::Int64);
  CHECK(b.as<std::int64_t>()[0] == 7);
}

TEST_CASE("npy rejects malformed files with the file name", "[npy]") {
  const std::string ok = "{'descr': '<f8', 'fortran_order': False, 'shape': (1,), }\n";
  const std::string eight("\0\0\0\0\0\0\xf0\x3f", 8);  // 1.0
  REQUIRE(parse_npy(handmade(ok, eight), "good.npy").as<double>()[0] == 1.0);

  auto expect_error = [](const std::vector<std::uint8_t>& bytes, const std::string& needle) {
    const std::string msg = message_of(bytes);
    INFO(msg);
    CHECK(msg.rfind("bad.npy: ", 0) == 0);
    CHECK(msg.find(needle) != std::string::npos);
  };
  auto good = handmade(ok, eight);
  auto bad_magic = good;
  bad_magic[1] = 'X';
  expect_error(bad_magic, "magic");
  expect_error(std::vector<std::uint8_t>(good.begin(), good.begin() + 8), "not a .npy");
  auto lying = good;
  lying[9] = 0x10;  // header length 4096+ in a 80-byte file
  expect_error(lying, "past the end");
  std::vector<std::uint8_t> truncated_header(good.begin(), good.begin() + 30);
  expect_error(truncated_header, "past the end");
  expect_error(handmade("{'descr': '<f8', 'shape': (1,), }\n", eight), "fortran_order");
  expect_error(handmade("{'descr': '<f8', 'fortran_order': True, 'shape': (1,), }\n", eight),
               "Fortran");
  expect_error(handmade("{'descr': '>f8', 'fortran_order': False, 'shape': (1,), }\n", eight),
               "big-endian");
  expect_error(handmade("{'descr': '<c16', 'fortran_order': False, 'shape': (1,), }\n", eight),
               "unsupported dtype");
  expect_error(
      handmade("{'descr': [('a', '<f8')], 'fortran_order': False, 'shape': (1,), }\n", eight),
      "structured");
  expect_error(handmade("{'descr': '<f8', 'fortran_order': False, 'shape': (-1,), }\n", eight),
               "dimension");
  expect_error(handmade(ok, eight.substr(0, 7)), "truncated data");
  expect_error(handmade(ok, eight + "x"), "trailing bytes");
  expect_error(handmade("{'descr': '<f8', 'fortran_order': False, 'shape': (1,), }", eight),
               "newline");
  expect_error(handmade("{'descr': '<f8', 'fortran_order': False, 'shape': (1,)\n", eight),
               "malformed");
  auto v9 = good;
  v9[6] = 9;
  expect_error(v9, "version");
}

TEST_CASE("read_npy names a missing file", "[npy]") {
  testing::ScratchDir dir("npy-missing");
  try {
    read_npy(dir / "nothing.npy");
    FAIL("no exception");
  } catch (const InvalidInput& e) {
    CHECK(std::string(e.what()).find("nothing.npy") != std::string::npos);
  }
}

TEST_CASE("Eigen conversions keep C order and check the dtype", "[npy]") {
  Eigen::MatrixXd m(2, 3);
  m << 1, 2, 3, 4, 5, 6;
  const NpyArray a = matrix_to_npy<double>(m);
  REQUIRE(a.shape == std::vector<std::int64_t>{2, 3});
  CHECK(a.as<double>()[1] == 2.0);  // row-major: (0,1) follows (0,0)
  CHECK(a.as<double>()[3] == 4.0);
  CHECK(npy_to_matrix<double>(a) == m);
  CHECK_THROWS_AS(a.as<float>(), InvalidInput);
  const Eigen::VectorXi v = Eigen::VectorXi::LinSpaced(4, 0, 3);
  const NpyArray b = matrix_to_npy<std::int32_t>(v);
  CHECK(b.shape == std::vector<std::int64_t>{4});
  CHECK(npy_to_vector<std::int32_t>(b) == v);
  NpyArray wrong = b;
  wrong.data.pop_back();
  CHECK_THROWS_AS(serialise_npy(wrong), InvalidInput);
}

TEST_CASE("npy files are readable by an independent reader (numpy's header rules)", "[npy]") {
  // Python's ast.literal_eval is what numpy.lib.format uses on the header; the data is then
  // unpacked with struct. No numpy needed.
  testing::ScratchDir dir("npy-python");
  const auto file = dir / "m.npy";
  write_npy(file, pattern_array<std::int64_t>({2, 3}));
  const std::string script =
      "import ast, struct, sys\n"
      "b = open(sys.argv[1], 'rb').read()\n"
      "assert b[:6] == b'\\x93NUMPY' and b[6:8] == b'\\x01\\x00'\n"
      "n = struct.unpack('<H', b[8:10])[0]\n"
      "assert (10 + n) % 64 == 0 and b[9 + n:10 + n] == b'\\n'\n"
      "h = ast.literal_eval(b[10:10 + n].decode('latin1'))\n"
      "assert sorted(h) == ['descr', 'fortran_order', 'shape'], h\n"
      "assert h['descr'] == '<i8' and h['fortran_order'] is False and h['shape'] == (2, 3)\n"
      "v = struct.unpack('<6q', b[10 + n:])\n"
      "assert list(v) == [(i * 7 + 3) % 251 for i in range(6)], v\n";
  testing::write_text(dir / "check.py", script);
  const std::string cmd = "python3 '" + (dir / "check.py").string() + "' '" + file.string() + "'";
  CHECK(std::system(cmd.c_str()) == 0);
}
