// Shared by the binding files: the core's progress reports handed to a JavaScript callback
// as {stage, iteration, evaluations, cost, fraction, ...}; the callback returning false asks
// the work to stop and return its best so far. No callback: never cancels.
#pragma once

#include <emscripten/val.h>

#include <utility>

#include "bamboo/progress.h"

namespace bamboo::wasm {

class JsProgress : public ProgressSink {
 public:
  explicit JsProgress(emscripten::val callback) : callback_(std::move(callback)) {}

  bool report(const Progress& p) override {
    if (callback_.isUndefined() || callback_.isNull()) return true;
    emscripten::val progress = emscripten::val::object();
    progress.set("stage", p.stage);
    progress.set("iteration", p.iteration);
    progress.set("evaluations", p.evaluations);
    progress.set("cost", p.cost);
    progress.set("fraction", p.fraction);
    add_fields(p, progress);
    return !callback_(progress).isFalse();
  }

 protected:
  /// A binding's own fields, set on each report before it is handed over.
  virtual void add_fields(const Progress&, emscripten::val&) {}

 private:
  emscripten::val callback_;
};

}  // namespace bamboo::wasm
