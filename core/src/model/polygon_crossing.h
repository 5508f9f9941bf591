// Whether a closed outline is a simple polygon (docs/formats.md, "outline_mm"): no two of its
// edges meet except neighbours at their shared point.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

namespace bamboo {

/// Edge i runs from point i to point i+1 (the last back to point 0). Returns the first pair
/// (i, j), i < j, in edge order whose edges meet although they should not, or nothing for a
/// simple polygon. Points must be finite and no two neighbours equal.
std::optional<std::pair<std::size_t, std::size_t>> first_crossing(
    const std::vector<Eigen::Vector2d>& outline);

}  // namespace bamboo
