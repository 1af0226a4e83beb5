// srmesh render MESH -o PNG [--array NAME] [--edges] [--size WxH]
#include "cli.h"
#include "render.h"

#include <vtkPolyData.h>

#include <cstdio>
#include <iostream>

namespace
{
void parse_size(const std::string& s, int& w, int& h)
{
  int n = 0;
  char x = 0;
  if (std::sscanf(s.c_str(), "%d%c%d%n", &w, &x, &h, &n) != 3 || (x != 'x' && x != 'X') ||
    n != static_cast<int>(s.size()))
  {
    throw srmesh::cli::usage_error("--size must look like WIDTHxHEIGHT (e.g. 800x600), got '" + s + "'");
  }
  if (w < 16 || h < 16 || w > 8192 || h > 8192)
  {
    throw srmesh::cli::usage_error("--size must be within 16x16 .. 8192x8192, got '" + s + "'");
  }
}

int render_main(int argc, char** argv)
{
  srmesh::cli::Args args("render", argc, argv, { "edges" });
  if (args.help())
  {
    std::cout
      << "usage: srmesh render MESH -o PNG [--array NAME] [--edges] [--size WxH] [--clip P]\n\n"
         "Renders MESH offscreen to PNG with a fixed camera fitted to its bounds (white\n"
         "background, no multisampling: the same input gives the same image).\n"
         "Needs an X display: run under 'xvfb-run -a' (Debian's VTK has no OSMesa/EGL).\n\n"
         "options:\n"
         "  -o PNG        output image\n"
         "  --array NAME  colour by this point (searched first) or cell array, with a colour bar\n"
         "  --edges       draw the triangle edges over the surface\n"
         "  --size WxH    image size in pixels (default 800x600)\n"
         "  --clip P      colour range from the P-th to the (100-P)-th percentile of the array\n"
         "                (default 0 = full range; e.g. 2 for curvature)\n";
    return 0;
  }
  args.expect_positionals(1, "one input mesh");
  const std::string out = args.require("output");
  srmesh::cli::claim_output(out, { "png" });
  srmesh::cli::RenderOptions options;
  options.array = args.get("array", "");
  if (args.has("array") && options.array.empty())
  {
    throw srmesh::cli::usage_error("--array needs a name (see srmesh render --help)");
  }
  options.edges = args.flag("edges");
  parse_size(args.get("size", "800x600"), options.width, options.height);
  options.clip_percent = args.get_double("clip", 0.0, 0.0, 49.0);
  args.finish();
  auto mesh = srmesh::cli::read_mesh(args.positionals()[0]);
  srmesh::cli::render_to_png(mesh, options, out);
  return 0;
}
} // namespace

SRMESH_COMMAND(30, "render", "offscreen PNG of a mesh (fixed camera, optional colouring, edges)",
  render_main);
