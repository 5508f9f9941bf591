// The coefficient file format (*.aero.json, data/aero/README.md): degrees in the file,
// radians inside. Every rejection is an InputError "field.path: reason".
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string>

#include "bamboo/aero.h"
#include "bamboo/error.h"
#include "bamboo/io.h"
#include "io/json_read.h"

namespace bamboo {
namespace {

using json_read::Json;
using json_read::member;
using json_read::object_member;
using json_read::type_name;

constexpr const char* kFormat = "bamboo-copter-aero";
constexpr int kVersion = 1;
constexpr const char* kPlateKind = "revolving-plate";
constexpr const char* kRbfKind = "rbf";
constexpr std::size_t kMaxNameBytes = 200;
constexpr std::size_t kMaxSourceBytes = 4000;

// accepted ranges of the file's numbers
struct Range {
  double min;
  double max;
};
constexpr Range kReynolds{1.0e-3, 1.0e7};  // a Reynolds number: must be positive
constexpr Range kCoefficient{0.0, 100.0};  // cl_max, cd_normal, friction
constexpr Range kAlpha_deg{-90.0, 90.0};
constexpr Range kAlphaWeight_per_rad{1.0e-6, 1.0e3};
constexpr Range kReynoldsWeight{1.0e-12, 1.0};
constexpr Range kWeight{-1.0e3, 1.0e3};  // RBF weights of c_d and c_l

double number(const Json& value, const std::string& path, Range range) {
  if (!value.is_number()) throw InputError(path + ": not a number, got " + type_name(value));
  const double x = value.get<double>();
  if (!std::isfinite(x)) throw InputError(path + ": not a finite number");
  if (x < range.min || x > range.max) {
    const std::string why = range.min > 0.0 && x <= 0.0
                                ? "must be positive, got "
                                : "must be within " + format_number(range.min) + ".." +
                                      format_number(range.max) + ", got ";
    throw InputError(path + ": " + why + format_number(x));
  }
  return x;
}

double number_member(const Json& object, const std::string& key, const std::string& path,
                     Range range) {
  return number(member(object, key, path), path, range);
}

std::string string_member(const Json& object, const std::string& key, const std::string& path,
                          std::size_t max_bytes) {
  const Json& value = member(object, key, path);
  if (!value.is_string()) throw InputError(path + ": expected a string, got " + type_name(value));
  std::string text = value.get<std::string>();
  if (text.size() > max_bytes) {
    throw InputError(path + ": longer than " + std::to_string(max_bytes) + " bytes");
  }
  return text;
}

void read_reynolds_range(const Json& root, AeroModel& model) {
  const Json& range = member(root, "reynolds_range", "reynolds_range");
  if (!range.is_array() || range.size() != 2) {
    throw InputError("reynolds_range: expected [min, max]");
  }
  model.reynolds_min = number(range[0], "reynolds_range[0]", kReynolds);
  model.reynolds_max = number(range[1], "reynolds_range[1]", kReynolds);
  if (!(model.reynolds_min < model.reynolds_max)) {
    throw InputError("reynolds_range: min must be below max, got [" +
                     format_number(model.reynolds_min) + ", " + format_number(model.reynolds_max) +
                     "]");
  }
}

// `prefix` is the path of the object holding "parameters" ("" at the top level)
RevolvingPlateModel read_plate(const Json& root, const std::string& prefix = "") {
  const std::string path = prefix + "parameters";
  const Json& p = object_member(root, "parameters", path);
  RevolvingPlateModel plate;
  plate.cl_max = number_member(p, "cl_max", path + ".cl_max", kCoefficient);
  plate.cd_normal = number_member(p, "cd_normal", path + ".cd_normal", kCoefficient);
  plate.friction = number_member(p, "friction", path + ".friction", kCoefficient);
  return plate;
}

// the optional "prior" of an rbf file: {"model": "revolving-plate", "parameters": {...}}
void read_prior(const Json& root, AeroModel& model) {
  if (!root.contains("prior")) return;
  const Json& prior = object_member(root, "prior", "prior");
  const Json& kind = member(prior, "model", "prior.model");
  if (!kind.is_string() || kind.get<std::string>() != kPlateKind) {
    throw InputError(std::string("prior.model: expected \"") + kPlateKind + "\"");
  }
  model.plate = read_plate(prior, "prior.");
  model.rbf_on_plate = true;
}

RbfModel read_rbf(const Json& root) {
  RbfModel rbf;
  const Json& w = object_member(root, "distance_weights", "distance_weights");
  rbf.alpha_weight_per_rad =
      number_member(w, "alpha_per_rad", "distance_weights.alpha_per_rad", kAlphaWeight_per_rad);
  rbf.reynolds_weight = number_member(w, "reynolds", "distance_weights.reynolds", kReynoldsWeight);

  const Json& centers = member(root, "centers", "centers");
  if (!centers.is_array())
    throw InputError(std::string("centers: expected an array, got ") + type_name(centers));
  if (centers.empty()) throw InputError("centers: at least one centre is needed");
  if (centers.size() > static_cast<std::size_t>(kMaxRbfCenters)) {
    throw InputError("centers: " + std::to_string(centers.size()) + " centres, at most " +
                     std::to_string(kMaxRbfCenters));
  }
  for (std::size_t k = 0; k < centers.size(); ++k) {
    const std::string path = "centers[" + std::to_string(k) + "]";
    const Json& c = centers[k];
    if (!c.is_object()) throw InputError(path + ": expected an object, got " + type_name(c));
    RbfCenter center;
    center.alpha_rad = deg_to_rad(number_member(c, "alpha_deg", path + ".alpha_deg", kAlpha_deg));
    center.reynolds = number_member(c, "reynolds", path + ".reynolds", kReynolds);
    center.cd_weight = number_member(c, "cd_weight", path + ".cd_weight", kWeight);
    center.cl_weight = number_member(c, "cl_weight", path + ".cl_weight", kWeight);
    rbf.centers.push_back(center);
  }
  return rbf;
}

// The shortest decimal of degrees that reads back as exactly `rad`, so that
// read(write(m)) == m and 45 stays 45 (not 45.00000000000001).
double degrees_for_file(double rad) {
  return json_read::shortest_file_value(rad, rad_to_deg, deg_to_rad);
}

double finite(double x, const std::string& path) {
  if (!std::isfinite(x)) throw InputError(path + ": not a finite number");
  return x;
}

}  // namespace

AeroModel read_aero_json(const std::string& text) {
  const Json root = json_read::parse(text);
  json_read::check_header(root, kFormat, "aero");

  AeroModel model;
  model.name = string_member(root, "name", "name", kMaxNameBytes);
  model.source =
      root.contains("source") ? string_member(root, "source", "source", kMaxSourceBytes) : "";
  read_reynolds_range(root, model);

  const Json& kind = member(root, "model", "model");
  if (!kind.is_string())
    throw InputError(std::string("model: expected a string, got ") + type_name(kind));
  const std::string name = kind.get<std::string>();
  if (name == kPlateKind) {
    model.kind = AeroModel::Kind::RevolvingPlate;
    model.plate = read_plate(root);
  } else if (name == kRbfKind) {
    model.kind = AeroModel::Kind::Rbf;
    model.rbf = read_rbf(root);
    read_prior(root, model);
  } else {
    throw InputError("model: unknown kind " + kind.dump() + " (expected \"" + kPlateKind +
                     "\" or \"" + kRbfKind + "\")");
  }
  return model;
}

std::string write_aero_json(const AeroModel& model) {
  Json root;
  root["format"] = kFormat;
  root["version"] = kVersion;
  root["name"] = model.name;
  root["model"] = model.kind == AeroModel::Kind::Rbf ? kRbfKind : kPlateKind;
  root["source"] = model.source;
  root["reynolds_range"] = Json::array(
      {finite(model.reynolds_min, "reynolds_min"), finite(model.reynolds_max, "reynolds_max")});
  if (model.kind == AeroModel::Kind::RevolvingPlate) {
    Json& p = root["parameters"];
    p["cl_max"] = finite(model.plate.cl_max, "plate.cl_max");
    p["cd_normal"] = finite(model.plate.cd_normal, "plate.cd_normal");
    p["friction"] = finite(model.plate.friction, "plate.friction");
  } else {
    if (model.rbf_on_plate) {
      Json& prior = root["prior"];
      prior["model"] = kPlateKind;
      Json& p = prior["parameters"];
      p["cl_max"] = finite(model.plate.cl_max, "plate.cl_max");
      p["cd_normal"] = finite(model.plate.cd_normal, "plate.cd_normal");
      p["friction"] = finite(model.plate.friction, "plate.friction");
    }
    Json& w = root["distance_weights"];
    w["alpha_per_rad"] = finite(model.rbf.alpha_weight_per_rad, "rbf.alpha_weight_per_rad");
    w["reynolds"] = finite(model.rbf.reynolds_weight, "rbf.reynolds_weight");
    Json& centers = root["centers"] = Json::array();
    for (std::size_t k = 0; k < model.rbf.centers.size(); ++k) {
      const RbfCenter& c = model.rbf.centers[k];
      const std::string path = "rbf.centers[" + std::to_string(k) + "]";
      Json out;
      out["alpha_deg"] = degrees_for_file(finite(c.alpha_rad, path + ".alpha_rad"));
      out["reynolds"] = finite(c.reynolds, path + ".reynolds");
      out["cd_weight"] = finite(c.cd_weight, path + ".cd_weight");
      out["cl_weight"] = finite(c.cl_weight, path + ".cl_weight");
      centers.push_back(std::move(out));
    }
  }
  // invalid UTF-8 in a name set by code is replaced rather than thrown
  return root.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

}  // namespace bamboo
