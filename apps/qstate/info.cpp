// qstate info and qstate verify.

#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "qstate.hpp"
#include "specquad/core/errors.hpp"
#include "specquad/store/state.hpp"

namespace specquad::qstate {
namespace fs = std::filesystem;
using store::Json;
namespace {

using Row = std::vector<std::string>;

/// Prints `rows` as left-aligned columns, two spaces apart, indented by two spaces.
void print_table(const std::vector<Row>& rows) {
  std::vector<std::size_t> widths;
  for (const auto& row : rows)
    for (std::size_t c = 0; c < row.size(); ++c) {
      if (widths.size() <= c) widths.push_back(0);
      widths[c] = std::max(widths[c], row[c].size());
    }
  for (const auto& row : rows) {
    std::string line = " ";
    for (std::size_t c = 0; c < row.size(); ++c) {
      line += ' ';
      line += row[c];
      if (c + 1 < row.size()) line += std::string(widths[c] - row[c].size() + 1, ' ');
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    std::cout << line << '\n';
  }
}

/// A JSON value for display: strings without quotes, everything else compact JSON.
std::string show(const Json& v) {
  if (v.is_string()) return v.get<std::string>();
  return v.dump(-1, ' ', false, Json::error_handler_t::replace);
}

std::string human_size(std::uintmax_t bytes) {
  const char* units[] = {"B", "KiB", "MiB", "GiB", "TiB"};
  double value = static_cast<double>(bytes);
  int unit = 0;
  while (value >= 1024 && unit < 4) {
    value /= 1024;
    ++unit;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, unit == 0 ? "%.0f %s" : "%.1f %s", value, units[unit]);
  return buf;
}

std::string shape_text(const Json& shape) {
  std::string s = "(";
  for (std::size_t i = 0; i < shape.size(); ++i) s += (i ? ", " : "") + show(shape[i]);
  return s + (shape.size() == 1 ? ",)" : ")");
}

void print_section(const std::string& title, const Json& object) {
  std::cout << '\n' << title << '\n';
  if (object.empty()) {
    std::cout << "  (none)\n";
    return;
  }
  std::vector<Row> rows;
  for (const auto& [key, value] : object.items()) rows.push_back({key, show(value)});
  print_table(rows);
}

void print_inputs(const Json& inputs) {
  std::cout << "\ninputs\n";
  if (inputs.empty()) {
    std::cout << "  (none)\n";
    return;
  }
  std::vector<Row> rows = {{"name", "kind", "path", "stage", "sha256"}};
  for (const auto& in : inputs)
    rows.push_back({show(in.value("name", Json())), show(in.value("kind", Json())),
                    show(in.value("path", Json())), in.contains("stage") ? show(in["stage"]) : "-",
                    show(in.value("sha256", Json())).substr(0, 12)});
  print_table(rows);
}

void print_outputs(const fs::path& dir, const Json& outputs) {
  std::cout << "\noutputs\n";
  std::vector<Row> rows = {{"name", "format", "dtype", "shape", "size", "note"}};
  for (const auto& out : outputs) {
    std::error_code ec;
    const auto bytes = fs::file_size(dir / out.value("file", ""), ec);
    std::string note;
    if (out.contains("csr")) {
      const Json& csr = out["csr"];
      const Json shape = csr.value("shape", Json::array());
      note = "CSR " + show(csr.value("matrix", Json())) + " " +
             (shape.size() == 2 ? show(shape[0]) + " x " + show(shape[1]) : show(shape)) +
             ", nnz " + show(csr.value("nnz", Json()));
    }
    rows.push_back({show(out.value("name", Json())), show(out.value("format", Json())),
                    out.contains("dtype") ? show(out["dtype"]) : "-",
                    out.contains("shape") ? shape_text(out["shape"]) : "-",
                    ec ? "missing" : human_size(bytes), note});
  }
  print_table(rows);
}

void print_timings(const Json& timings) {
  std::cout << "\ntimings\n";
  std::vector<Row> rows;
  for (const auto& [phase, seconds] : timings.items()) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3f s", seconds.is_number() ? seconds.get<double>() : 0.0);
    rows.push_back({phase, buf});
  }
  print_table(rows);
}

/// Number of files verify_outputs() and verify_inputs() hash for `m`.
std::size_t hashed_file_count(const Json& m) {
  std::size_t n = m.at("outputs").size();
  for (const auto& in : m.at("inputs")) {
    ++n;
    if (in.contains("files") && in["files"].is_object()) n += in["files"].size();
  }
  return n;
}

}  // namespace

void print_info(const std::filesystem::path& dir) {
  const store::StateReader state(dir);
  const Json& m = state.manifest();
  std::vector<Row> head = {
      {"state", dir.string()},
      {"stage", state.stage()},
      {"tool", "specquad " + show(m.value("tool_version", Json("?"))) + " (manifest schema " +
                   show(m.value("schema_version", Json("?"))) + ")"},
      {"command", show(m.value("command", Json("")))}};
  print_table(head);
  print_section("parameters", state.parameters());
  print_inputs(m.at("inputs"));
  print_outputs(state.dir(), m.at("outputs"));
  print_timings(m.value("timings", Json::object()));
  char mem[48];
  std::snprintf(mem, sizeof mem, "%.1f MiB",
                static_cast<double>(m.value("peak_memory_bytes", 0.0)) / (1024.0 * 1024.0));
  std::cout << "\npeak memory  " << mem << '\n';
  print_section("metrics", state.metrics());
}

void verify(const std::filesystem::path& dir) {
  const store::StateReader state(dir);
  std::vector<store::HashMismatch> mismatches = state.verify_outputs();
  for (auto& m : state.verify_inputs()) mismatches.push_back(std::move(m));
  const std::size_t total = hashed_file_count(state.manifest());
  for (const auto& m : mismatches) {
    if (m.actual == "missing" || m.actual == "unreadable")
      std::cout << m.actual << ": " << m.file << " (recorded sha256 " << m.expected.substr(0, 12)
                << ")\n";
    else
      std::cout << "changed: " << m.file << " (recorded sha256 " << m.expected.substr(0, 12)
                << ", now " << m.actual.substr(0, 12) << ")\n";
  }
  if (!mismatches.empty())
    throw InvalidInput(dir.string() + ": " + std::to_string(mismatches.size()) + " of " +
                       std::to_string(total) + " files changed since the state was written");
  std::cout << "ok: " << total << " files verified\n";
}

}  // namespace specquad::qstate
