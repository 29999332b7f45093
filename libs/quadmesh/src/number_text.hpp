#pragma once
// Numbers as text for the exporters: locale-independent and deterministic.

#include <string>

namespace specquad::quadmesh::detail {

/// `v` with 17 significant digits (what printf's %.17g gives): reads back to exactly `v`.
std::string g17(double v);

}  // namespace specquad::quadmesh::detail
