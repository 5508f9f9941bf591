// A pattern too big for one page, printed on several that tape together (docs/fabricate.md
// "Pages that tape together"): tiles of the printable size in a grid, each overlapping its
// right and lower neighbours by a strip that both pages show. In that strip both pages print
// the same two crosses and an "A1 / A2" label; the later page (right or below) has a dashed
// line along its edge: cut there, lay it on its neighbour with the crosses on each other, tape.
#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include "bamboo/error.h"
#include "fabricate/parts.h"

namespace bamboo::fab {
namespace {

constexpr double kCrossArm_mm = 3.0;
constexpr double kEps_mm = 1e-9;
constexpr double kMaxTiles =
    40;  // pages of wings a class would print and tape (a 1 m wing takes 6)

// the leftmost start at or after `at` where [start, start + size] lies on one tile of step
// `step` and length `length` (unchanged when the piece is longer than a tile)
double fit_on_one_tile(double at, double size, double step, double length) {
  if (size > length) return at;
  const double tile = std::floor(at / step + kEps_mm);
  return at + size <= tile * step + length + kEps_mm ? at : (tile + 1) * step;
}

// how many tiles of step `step` and length `length` cover [0, used] (a double, so that a
// huge design is refused before it is counted in ints)
double tiles_across(double used, double step, double length) {
  return used <= length + kEps_mm ? 1.0 : 1.0 + std::ceil((used - length) / step - kEps_mm);
}

std::string tile_name(int row, int column) {
  // rows A..Z, then AA, AB ...
  const auto letter = [](int k) { return std::string(1, static_cast<char>('A' + k)); };
  return (row < 26 ? letter(row) : letter(row / 26 - 1) + letter(row % 26)) +
         std::to_string(column + 1);
}

std::string cross(double x, double y) {
  std::ostringstream o;
  o << "<path class=\"align-cross\" d=\"M " << num(x - kCrossArm_mm) << ' ' << num(y) << " L "
    << num(x + kCrossArm_mm) << ' ' << num(y) << " M " << num(x) << ' ' << num(y - kCrossArm_mm)
    << " L " << num(x) << ' ' << num(y + kCrossArm_mm) << "\"/>\n";
  return o.str();
}

}  // namespace

void tile_pack(std::vector<Item>& items, const TileGrid& grid, double gap) {
  double widest = 0.0;
  for (const Item& item : items) widest = std::max(widest, item.width_mm);
  const double columns = tiles_across(widest, grid.step_x(), grid.tile_width_mm);
  const double plane_width = (columns - 1) * grid.step_x() + grid.tile_width_mm;

  std::vector<std::size_t> order(items.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return items[a].height_mm > items[b].height_mm;
  });
  double x = 0.0, y = 0.0, row_height = 0.0;
  bool row_open = false;
  for (const std::size_t i : order) {
    Item& item = items[i];
    double at =
        row_open ? fit_on_one_tile(x, item.width_mm, grid.step_x(), grid.tile_width_mm) : 0.0;
    if (row_open && at + item.width_mm > plane_width + kEps_mm) {
      y += row_height + gap;
      row_open = false;
    }
    // a row starts with its tallest item: the whole row then sits on one row of tiles
    if (!row_open) {
      y = fit_on_one_tile(y, item.height_mm, grid.step_y(), grid.tile_height_mm);
      at = 0.0;
      row_height = 0.0;
      row_open = true;
    }
    item.x_mm = at;
    item.y_mm = y;
    x = at + item.width_mm + gap;
    row_height = std::max(row_height, item.height_mm);
  }
}

std::vector<SheetTile> tiles_for(const std::vector<Item>& items, const TileGrid& grid,
                                 std::size_t first_page) {
  double used_w = 0.0, used_h = 0.0;
  for (const Item& item : items) {
    used_w = std::max(used_w, item.x_mm + item.width_mm);
    used_h = std::max(used_h, item.y_mm + item.height_mm);
  }
  const double grid_tiles = tiles_across(used_w, grid.step_x(), grid.tile_width_mm) *
                            tiles_across(used_h, grid.step_y(), grid.tile_height_mm);
  if (grid_tiles > kMaxTiles) {
    throw InputError("wings: at 1:1 they would need up to " + num(grid_tiles, 0) +
                     " pages (at most " + num(kMaxTiles, 0) +
                     "); make them smaller, or use the laser-cut SVG");
  }
  const int columns = static_cast<int>(tiles_across(used_w, grid.step_x(), grid.tile_width_mm));
  const int rows = static_cast<int>(tiles_across(used_h, grid.step_y(), grid.tile_height_mm));
  std::vector<char> needed(static_cast<std::size_t>(rows * columns), 0);
  // the cell of a tile: the part of the plane no earlier tile shows (the last ones reach on)
  auto cell = [&](int index, double step, int count) {
    const double from = index * step;
    return std::make_pair(from, index + 1 == count ? 1e300 : from + step);
  };
  for (const Item& item : items) {
    const double x0 = item.x_mm, x1 = item.x_mm + item.width_mm;
    const double y0 = item.y_mm, y1 = item.y_mm + item.height_mm;
    // an item on one tile needs only that one; a bigger one every tile whose cell it meets
    const int c = static_cast<int>(std::floor(x0 / grid.step_x() + kEps_mm));
    const int r = static_cast<int>(std::floor(y0 / grid.step_y() + kEps_mm));
    if (x1 <= c * grid.step_x() + grid.tile_width_mm + kEps_mm &&
        y1 <= r * grid.step_y() + grid.tile_height_mm + kEps_mm) {
      needed[static_cast<std::size_t>(r * columns + c)] = 1;
      continue;
    }
    for (int row = 0; row < rows; ++row) {
      for (int column = 0; column < columns; ++column) {
        const auto [cx0, cx1] = cell(column, grid.step_x(), columns);
        const auto [cy0, cy1] = cell(row, grid.step_y(), rows);
        if (x0 < cx1 && x1 > cx0 && y0 < cy1 && y1 > cy0)
          needed[static_cast<std::size_t>(row * columns + column)] = 1;
      }
    }
  }
  std::vector<SheetTile> tiles;
  for (int row = 0; row < rows; ++row) {
    for (int column = 0; column < columns; ++column) {
      if (!needed[static_cast<std::size_t>(row * columns + column)]) continue;
      SheetTile tile;
      tile.name = tile_name(row, column);
      tile.page = first_page + tiles.size();
      tile.x_mm = column * grid.step_x();
      tile.y_mm = row * grid.step_y();
      tile.width_mm = grid.tile_width_mm;
      tile.height_mm = grid.tile_height_mm;
      tiles.push_back(tile);
    }
  }
  return tiles;
}

std::string tile_marks(const std::vector<SheetTile>& tiles, std::size_t index, const TileGrid& grid,
                       double font_mm, const std::string& cut_here) {
  const SheetTile& me = tiles[index];
  auto find = [&](double x, double y) -> const SheetTile* {
    for (const SheetTile& t : tiles) {
      if (std::abs(t.x_mm - x) < 1e-6 && std::abs(t.y_mm - y) < 1e-6) return &t;
    }
    return nullptr;
  };
  const double sx = grid.step_x(), sy = grid.step_y(), half = 0.5 * grid.overlap_mm;
  std::ostringstream o;
  o << "<g class=\"tile-marks\" fill=\"none\" stroke=\"#000\" stroke-width=\"0.3\">\n";
  std::ostringstream labels;
  // the strips shared with the left, right, upper and lower neighbours
  for (const auto& [dx, dy] :
       {std::pair{-1, 0}, std::pair{1, 0}, std::pair{0, -1}, std::pair{0, 1}}) {
    const SheetTile* other = find(me.x_mm + dx * sx, me.y_mm + dy * sy);
    if (!other) continue;
    const SheetTile& first = dx + dy < 0 ? *other : me;  // the left or upper one of the two
    const SheetTile& second = dx + dy < 0 ? me : *other;
    const std::string label = first.name + " / " + second.name;
    if (dx != 0) {
      const double x = second.x_mm + half;
      o << cross(x, me.y_mm + 0.2 * me.height_mm) << cross(x, me.y_mm + 0.8 * me.height_mm);
      const double y = me.y_mm + 0.5 * me.height_mm;
      // written top to bottom: Japanese stays upright, Latin letters lie on their side
      labels << svg_text(x, y, font_mm, label,
                         " class=\"overlap-label\" text-anchor=\"middle\" writing-mode=\"tb\"");
    } else {
      const double y = second.y_mm + half;
      o << cross(me.x_mm + 0.2 * me.width_mm, y) << cross(me.x_mm + 0.8 * me.width_mm, y);
      labels << svg_text(me.x_mm + 0.5 * me.width_mm, y + 0.35 * font_mm, font_mm, label,
                         " class=\"overlap-label\" text-anchor=\"middle\"");
    }
    // this page is the one laid on top: its cut line is its own edge
    if (&second == &me) {
      const bool vertical = dx != 0;
      o << "<path class=\"cut-line\" stroke-dasharray=\"3 2\" d=\"M " << num(me.x_mm) << ' '
        << num(me.y_mm) << " L " << num(vertical ? me.x_mm : me.x_mm + me.width_mm) << ' '
        << num(vertical ? me.y_mm + me.height_mm : me.y_mm) << "\"/>\n";
      // "cut here" just inside the edge, clear of the crosses and the label
      const double lx = vertical ? me.x_mm + 0.5 * font_mm + 0.5 : me.x_mm + 0.3 * me.width_mm;
      const double ly = vertical ? me.y_mm + 0.3 * me.height_mm : me.y_mm + font_mm;
      labels << svg_text(lx, ly, font_mm, cut_here, vertical ? " writing-mode=\"tb\"" : "");
    }
  }
  o << "</g>\n<g fill=\"#000\">\n" << labels.str() << "</g>\n";
  return o.str();
}

}  // namespace bamboo::fab
