// The file a run writes (-o), whatever its format: opened before the run (so that an unwritable
// path fails at once), fed as a sink, finished and committed after, and reported in one line.
#pragma once

#include <memory>
#include <string>

#include "cli/formats.hpp"
#include "cli/options.hpp"
#include "compiler/bytecode.hpp"
#include "io/atomic_file.hpp"
#include "io/dxf_sink.hpp"
#include "io/mesh_sink.hpp"
#include "io/scene.hpp"
#include "runtime/sink.hpp"

namespace anygeo::cli {

class Output {
 public:
  // `rules` names the makers of the faces (layers, groups, colours); `generation` is the one the
  // file holds; `title` heads pictures.
  Output(const Options& o, Format format, const Subdivision& rules, int generation, std::string title);
  Sink* sink() { return sink_; }  // null without -o
  // Closes the writers, draws pictures, renames the file into place; then says what was written.
  void commit();
  void report() const;

 private:
  const Options& options_;
  Format format_;
  const Subdivision& rules_;
  std::string title_;
  std::unique_ptr<AtomicFile> file_;
  std::unique_ptr<MeshSink> mesh_;
  std::unique_ptr<DxfSink> dxf_;
  std::unique_ptr<SceneSink> scene_;
  Sink* sink_ = nullptr;
};

}  // namespace anygeo::cli
