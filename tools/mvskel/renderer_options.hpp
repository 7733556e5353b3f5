#pragma once
// The options of the subcommands that run the simulator's renderers (render, bench): the GL
// context they draw with and whether each worker draws in a renderer process of its own.
#include <string>

#include <CLI/CLI.hpp>

#include "mvskel/sim/render/gl_context.hpp"
#include "mvskel/sim/simulator.hpp"

namespace mvskel::cli {

struct RendererArgs {
  std::string gl = "auto";
  std::string renderer_processes = "auto";

  sim::render::GlApi gl_api() const { return sim::render::parse_gl_api(gl, "--gl"); }
  sim::RendererProcesses processes() const {
    return sim::parse_renderer_processes(renderer_processes, "--renderer-processes");
  }
};

// --gl auto|osmesa|egl and --renderer-processes auto|never|always.
inline void add_renderer_options(CLI::App& app, RendererArgs& a) {
  app.add_option("--gl", a.gl, "OpenGL context of the simulator: auto (a GPU through EGL if there is one, else OSMesa), osmesa, egl")
      ->check(CLI::IsMember({"auto", "osmesa", "egl"}));
  app.add_option("--renderer-processes", a.renderer_processes,
                 "Each simulator worker's renderer in a process of its own: auto (with 2+ workers on llvmpipe, "
                 "whose contexts in one process rasterise one at a time), never, always; the output is the same")
      ->check(CLI::IsMember({"auto", "never", "always"}));
}

}  // namespace mvskel::cli
