// Embind glue for the fabrication exports (core/include/bamboo/fabricate.h). Options cross
// as JSON text, as on the command line; the results are SVG or JSON text.
#include "bamboo/fabricate.h"

#include <emscripten/bind.h>

#include <string>

#include "bamboo/io.h"
#include "guarded.h"

namespace {

using bamboo::wasm::guarded;
using emscripten::val;

val export_wings_svg(const std::string& design_text, const std::string& options_json) {
  return guarded([&] {
    return val(bamboo::export_wings_svg(bamboo::read_design_json(design_text), options_json));
  });
}

// {pages: [SVG text], page_width_mm, page_height_mm, tiles: ["A1", ...]}
val build_sheet(const std::string& design_text, const std::string& options_json) {
  return guarded([&] {
    const bamboo::BuildSheet sheet =
        bamboo::build_sheet(bamboo::read_design_json(design_text), options_json);
    val pages = val::array();
    for (const std::string& page : sheet.pages_svg) pages.call<void>("push", val(page));
    val tiles = val::array();
    for (const bamboo::SheetTile& tile : sheet.tiles) tiles.call<void>("push", val(tile.name));
    val out = val::object();
    out.set("pages", pages);
    out.set("page_width_mm", sheet.page_width_mm);
    out.set("page_height_mm", sheet.page_height_mm);
    out.set("tiles", tiles);
    return out;
  });
}

val joint_plan(const std::string& design_text, const std::string& options_json) {
  return guarded([&] {
    return val(bamboo::joint_plan_json(bamboo::read_design_json(design_text), options_json));
  });
}

val class_cutting(const std::string& request_json) {
  return guarded([&] { return val(bamboo::class_cutting_json(request_json)); });
}

}  // namespace

EMSCRIPTEN_BINDINGS(bamboo_fabricate) {
  emscripten::function("exportWingsSvg", &export_wings_svg);
  emscripten::function("buildSheet", &build_sheet);
  emscripten::function("jointPlan", &joint_plan);
  emscripten::function("classCutting", &class_cutting);
}
