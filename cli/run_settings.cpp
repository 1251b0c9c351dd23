#include "cli/run_settings.hpp"

#include <fmt/format.h>

namespace anygeo::cli {

RunSettings run_settings(const Options& o) {
  RunSettings s;
  s.generations = o.generations;
  s.unmatched = o.unmatched;
  s.threads = o.threads;
  s.units_per_task = o.units_per_task;
  s.seed = o.seed;
  if (!o.start_mesh.empty()) s.start = read_mesh(o.start_mesh);
  if (o.relief && !o.face_frames) {
    s.frame = StartFrame::direction;
    s.direction = *o.relief;
  } else if (o.face_frames) {
    s.frame = StartFrame::face;
  }
  return s;
}

WriterSettings writer_settings(const Options& o, WriterSettings defaults) {
  WriterSettings w = std::move(defaults);
  w.weld = o.weld;
  w.color_by = parse_color_by(o.color_by);
  w.view = o.view;
  const PictureStyle headed = w.picture;
  w.picture = o.picture;
  w.picture.title = headed.title;
  w.picture.count_in_title = headed.count_in_title;
  w.outlines = o.outlines;
  w.synced = o.synced;
  w.solid = o.solid;
  return w;
}

WriterSettings cut_sheet_settings(const Options& o, WriterSettings defaults) {
  WriterSettings w = writer_settings(o, std::move(defaults));
  w.solid.reset();
  w.cut_sheet = o.cut_sheet;
  return w;
}

namespace {

void say_over_limit(const Options& o, const std::string& purpose, const FaceLimitError& e, const std::string& detail) {
  fmt::print(stderr, "anygeo-run: {} {} {} faces{}, more than --max-faces {}{}; raise it to {}\n", e.subject,
             e.bound ? "may have up to" : "has",
             e.faces == ~Count(0) ? std::string("more than 2^128") : to_string(e.faces, true),
             e.expected ? fmt::format(" (about {} by the mean over seeds)", about(*e.expected)) : "", o.max_faces,
             detail, purpose);
}

}  // namespace

bool within_face_limit(const Options& o, const std::string& purpose, const std::function<void()>& attempt,
                       const std::string& detail) {
  try {
    attempt();
    return true;
  } catch (const FaceLimitError& e) {
    say_over_limit(o, purpose, e, detail);
    return false;
  }
}

bool within_face_limit(const Options& o, const std::string& purpose, const Plan& plan, const std::string& detail) {
  if (!plan.refusal()) return true;
  say_over_limit(o, purpose, *plan.refusal(), detail);
  return false;
}

}  // namespace anygeo::cli
