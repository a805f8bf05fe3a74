// Copyright (c) 2026 Point_set_skeletonization contributors.
// All rights reserved.
// This file is part of Point_set_skeletonization, a CGAL-style package (not part of CGAL).
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Point_set_skeletonization developers

#ifndef CGAL_POINT_SET_SKELETONIZATION_IO_WRITE_SKELETON_H
#define CGAL_POINT_SET_SKELETONIZATION_IO_WRITE_SKELETON_H

#include <CGAL/boost/graph/split_graph_into_polylines.h>
#include <CGAL/property_map.h>
#include <CGAL/Point_set_skeletonization/Skeleton.h>

#include <boost/graph/adjacency_list.hpp>
#include <boost/range/iterator_range.hpp>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <climits>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <locale>
#include <ostream>
#include <random>
#include <string>
#include <system_error>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Point_set_skeletonization {
namespace IO {

/// \cond SKIP_IN_MANUAL
namespace internal {

typedef std::array<double, 3> Coordinates;

template <class GT>
Coordinates point_coordinates(const GT& traits, const typename GT::Point_3& p)
{
  static_assert(std::is_same<typename GT::FT, double>::value,
                "the skeleton writers need a traits class with double as FT");
  return {{ traits.compute_x_3_object()(p),
            traits.compute_y_3_object()(p),
            traits.compute_z_3_object()(p) }};
}

// The writers switch the stream to the classic locale (a decimal comma would break
// PLY and SVG) and to their own precision; this puts the caller's settings back.
class Stream_format_guard
{
public:
  Stream_format_guard(std::ostream& os, std::streamsize precision)
    : m_os(os), m_flags(os.flags()), m_precision(os.precision()),
      m_locale(os.imbue(std::locale::classic()))
  {
    m_os.unsetf(std::ios_base::floatfield);
    m_os.precision(precision);
  }

  ~Stream_format_guard()
  {
    m_os.flags(m_flags);
    m_os.precision(m_precision);
    m_os.imbue(m_locale);
  }

  Stream_format_guard(const Stream_format_guard&) = delete;
  Stream_format_guard& operator=(const Stream_format_guard&) = delete;

private:
  std::ostream& m_os;
  std::ios_base::fmtflags m_flags;
  std::streamsize m_precision;
  std::locale m_locale;
};

// 17 significant digits make every double round-trip exactly.
const std::streamsize full_double_precision = std::numeric_limits<double>::max_digits10;

template <class GT>
class Polyline_text_visitor
{
  typedef Skeleton<GT> Graph;
  typedef typename boost::graph_traits<Graph>::vertex_descriptor vertex_descriptor;

public:
  Polyline_text_visitor(std::ostream& os, const Graph& skeleton)
    : m_os(os), m_skeleton(skeleton)
  {}

  void start_new_polyline() { m_nodes.clear(); }
  void add_node(vertex_descriptor v) { m_nodes.push_back(v); }

  void end_polyline()
  {
    const GT traits;
    m_os << m_nodes.size();
    for(vertex_descriptor v : m_nodes)
    {
      const Coordinates c = point_coordinates(traits, m_skeleton[v].point);
      m_os << ' ' << c[0] << ' ' << c[1] << ' ' << c[2];
    }
    m_os << '\n';
  }

private:
  std::ostream& m_os;
  const Graph& m_skeleton;
  std::vector<vertex_descriptor> m_nodes;
};

// XML 1.0 forbids most control characters, even escaped, so they become spaces.
inline void write_xml_escaped(std::ostream& os, const std::string& text)
{
  for(char ch : text)
  {
    switch(ch)
    {
      case '&': os << "&amp;"; break;
      case '<': os << "&lt;"; break;
      case '>': os << "&gt;"; break;
      case '"': os << "&quot;"; break;
      case '\'': os << "&apos;"; break;
      default:
        if(static_cast<unsigned char>(ch) < 0x20 && ch != '\t' && ch != '\n' && ch != '\r')
          os << ' ';
        else
          os << ch;
    }
  }
}

// Writes x rounded to 0.1 px without a useless ".0": coordinates dominate the file size.
inline void write_svg_number(std::ostream& os, double x)
{
  if(!std::isfinite(x) || std::abs(x) > 1e15)
    x = 0;
  const long long tenths = std::llround(x * 10.);
  const unsigned long long magnitude =
    tenths < 0 ? static_cast<unsigned long long>(-tenths) : static_cast<unsigned long long>(tenths);
  if(tenths < 0)
    os << '-';
  os << magnitude / 10;
  if(magnitude % 10 != 0)
    os << '.' << magnitude % 10;
}

// An orthographic view: screen right is `u_axis`, screen up is `v_sign * v_axis`,
// and the viewer looks from `depth_sign * depth_axis`, so that every view is a rotation.
struct Svg_view
{
  const char* label;
  const char* axes;
  int u_axis;
  int v_axis;
  double v_sign;
  int depth_axis;
  double depth_sign;
};

// Placement of one view in its panel, with the scale shared by all panels.
struct Svg_panel
{
  Svg_view view;
  double center_x, center_y;   // screen position of the box center
  Coordinates box_center;
  double scale;

  double x(const Coordinates& c) const { return center_x + (c[view.u_axis] - box_center[view.u_axis]) * scale; }
  double y(const Coordinates& c) const
  {
    return center_y - view.v_sign * (c[view.v_axis] - box_center[view.v_axis]) * scale;
  }
};

inline void write_svg_attribute(std::ostream& os, const char* name, double value)
{
  os << ' ' << name << "=\"";
  write_svg_number(os, value);
  os << '"';
}

inline void extend_box(const Coordinates& c, Coordinates& box_min, Coordinates& box_max)
{
  for(int k = 0; k < 3; ++k)
  {
    box_min[k] = (std::min)(box_min[k], c[k]);
    box_max[k] = (std::max)(box_max[k], c[k]);
  }
}

template <class Iterator, class PointMap, class GT>
void collect_svg_points(Iterator first, Iterator beyond, PointMap point_map, const GT& traits,
                        std::size_t max_drawn, std::vector<Coordinates>& drawn,
                        Coordinates& box_min, Coordinates& box_max)
{
  const std::size_t n = static_cast<std::size_t>(std::distance(first, beyond));
  // Deterministic stride, so that two runs on the same input give the same picture.
  const std::size_t stride = n > max_drawn ? (n + max_drawn - 1) / max_drawn : 1;
  drawn.reserve(n / stride + 1);
  std::size_t i = 0;
  for(Iterator it = first; it != beyond; ++it, ++i)
  {
    const Coordinates c = point_coordinates(traits, get(point_map, *it));
    extend_box(c, box_min, box_max);
    if(i % stride == 0)
      drawn.push_back(c);
  }
}

// Layout in px: three panels of `panel_width` x `panel_height()` with a label band on top
// and a square drawing area of side `drawing_size()` inside it, and a caption line below.
struct Svg_layout
{
  double margin = 10, panel_width = 320, label_height = 24, padding = 15, caption_height = 24;

  double panel_height() const { return label_height + panel_width; }
  double drawing_size() const { return panel_width - 2 * padding; }
  double width() const { return 4 * margin + 3 * panel_width; }
  double height() const { return 2 * margin + panel_height() + caption_height + margin / 2; }
  double panel_left(int p) const { return margin + p * (panel_width + margin); }
};

const int svg_grey_levels = 12;

inline void write_svg_header(std::ostream& os, const Svg_layout& layout, const std::string& caption)
{
  os << "<?xml version=\"1.0\" encoding=\"UTF-8\" standalone=\"no\"?>\n"
     << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\"";
  write_svg_attribute(os, "width", layout.width());
  write_svg_attribute(os, "height", layout.height());
  os << " viewBox=\"0 0 ";
  write_svg_number(os, layout.width());
  os << ' ';
  write_svg_number(os, layout.height());
  os << "\">\n";
  os << "<title>";
  write_xml_escaped(os, caption);
  os << "</title>\n";
  os << "<rect width=\"100%\" height=\"100%\" fill=\"#f4f4f4\"/>\n";
}

// the frame of a panel and its two labels (the view's name and its axes)
inline void write_svg_panel_frame(std::ostream& os, const Svg_layout& layout, const Svg_view& view,
                                  double left, double top)
{
  os << "<rect class=\"panel\"";
  write_svg_attribute(os, "x", left);
  write_svg_attribute(os, "y", top);
  write_svg_attribute(os, "width", layout.panel_width);
  write_svg_attribute(os, "height", layout.panel_height());
  os << " fill=\"white\" stroke=\"#8c8c8c\" stroke-width=\"1\"/>\n";

  os << "<text class=\"label\"";
  write_svg_attribute(os, "x", left + 8);
  write_svg_attribute(os, "y", top + 17);
  os << " font-family=\"sans-serif\" font-size=\"14\" font-weight=\"bold\" fill=\"#303030\">"
     << view.label << "</text>\n";
  os << "<text";
  write_svg_attribute(os, "x", left + layout.panel_width - 8);
  write_svg_attribute(os, "y", top + 17);
  os << " text-anchor=\"end\" font-family=\"sans-serif\" font-size=\"11\" fill=\"#808080\">"
     << view.axes << "</text>\n";
}

// the points of one panel, as dots in grey levels by depth
inline void write_svg_points(std::ostream& os, const Svg_panel& panel, const std::vector<Coordinates>& drawn,
                             const Coordinates& box_min, const Coordinates& box_max)
{
  const Svg_view& view = panel.view;
  // Painter's order: the farthest (lightest) grey level first, so near points stay on top.
  const double depth_low = view.depth_sign > 0 ? box_min[view.depth_axis] : -box_max[view.depth_axis];
  const double depth_range = box_max[view.depth_axis] - box_min[view.depth_axis];
  std::vector<std::vector<const Coordinates*> > levels(svg_grey_levels);
  for(const Coordinates& c : drawn)
  {
    const double nearness = depth_range > 0
                              ? (view.depth_sign * c[view.depth_axis] - depth_low) / depth_range
                              : 0.5;
    const int level = (std::min)(svg_grey_levels - 1,
                                 (std::max)(0, static_cast<int>(nearness * svg_grey_levels)));
    levels[level].push_back(&c);
  }
  os << "<g class=\"points\" fill=\"none\" stroke-width=\"1.6\" stroke-linecap=\"round\">\n";
  for(int level = 0; level < svg_grey_levels; ++level)
  {
    if(levels[level].empty())
      continue;
    // From light grey (far) to dark grey (near).
    const int grey = 212 - (level * 112) / (svg_grey_levels - 1);
    os << "<path stroke=\"rgb(" << grey << ',' << grey << ',' << grey << ")\" d=\"";
    for(const Coordinates* c : levels[level])
    {
      // A zero-length segment with round caps is a dot, at a third of a circle's size.
      os << 'M';
      write_svg_number(os, panel.x(*c));
      os << ' ';
      write_svg_number(os, panel.y(*c));
      os << "h0";
    }
    os << "\"/>\n";
  }
  os << "</g>\n";
}

// a circle of radius `radius` on each vertex whose degree passes `selected`
template <class Graph, class Degree_test>
void write_svg_circles(std::ostream& os, const Svg_panel& panel, const Graph& skeleton,
                       const std::vector<Coordinates>& vertex_coordinates, Degree_test selected,
                       const char* radius)
{
  for(auto v : boost::make_iterator_range(boost::vertices(skeleton)))
    if(selected(boost::degree(v, skeleton)))
    {
      os << "<circle";
      write_svg_attribute(os, "cx", panel.x(vertex_coordinates[v]));
      write_svg_attribute(os, "cy", panel.y(vertex_coordinates[v]));
      os << " r=\"" << radius << "\"/>\n";
    }
}

// the skeleton in one panel: edges, then endpoints, then junctions
template <class Graph>
void write_svg_skeleton(std::ostream& os, const Svg_panel& panel, const Graph& skeleton,
                        const std::vector<Coordinates>& vertex_coordinates)
{
  os << "<g class=\"skeleton\" stroke=\"crimson\" stroke-width=\"2.5\" stroke-linecap=\"round\">\n";
  for(auto e : boost::make_iterator_range(boost::edges(skeleton)))
  {
    const Coordinates& a = vertex_coordinates[boost::source(e, skeleton)];
    const Coordinates& b = vertex_coordinates[boost::target(e, skeleton)];
    os << "<line";
    write_svg_attribute(os, "x1", panel.x(a));
    write_svg_attribute(os, "y1", panel.y(a));
    write_svg_attribute(os, "x2", panel.x(b));
    write_svg_attribute(os, "y2", panel.y(b));
    os << "/>\n";
  }
  os << "</g>\n";

  typedef typename boost::graph_traits<Graph>::degree_size_type Degree;
  os << "<g class=\"endpoints\" fill=\"#1f5fd6\" stroke=\"white\" stroke-width=\"0.8\">\n";
  write_svg_circles(os, panel, skeleton, vertex_coordinates, [](Degree d) { return d == 1; }, "3");
  os << "</g>\n";

  os << "<g class=\"junctions\" fill=\"#ff8c00\" stroke=\"#5a3000\" stroke-width=\"1\">\n";
  write_svg_circles(os, panel, skeleton, vertex_coordinates, [](Degree d) { return d >= 3; }, "5");
  os << "</g>\n";
}

} // namespace internal
/// \endcond

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief writes `skeleton` to `os` as an ASCII PLY file.
///
/// The file has an element `vertex` with the `double` properties `x`, `y`, `z` and `radius`,
/// and an element `edge` with the `int` properties `vertex1` and `vertex2`, the indices of the
/// edge's vertices. Coordinates are written with 17 significant digits, so that they read back
/// exactly. MeshLab and CloudCompare open the file (and show the vertices).
/// The format flags, precision and locale of `os` are restored before returning.
///
/// \tparam GT a model of `PointSetSkeletonizationTraits` with `double` as `FT`
///
/// \param os the output stream
/// \param skeleton the skeleton to write
///
/// \returns `true` if the stream is in a good state after writing, `false` otherwise
///          (or if the skeleton has more than `INT_MAX` vertices).
template <class GT>
bool write_PLY(std::ostream& os, const Skeleton<GT>& skeleton)
{
  typedef Skeleton<GT> Graph;
  typedef typename boost::graph_traits<Graph>::vertex_descriptor vertex_descriptor;
  typedef typename boost::graph_traits<Graph>::edge_descriptor edge_descriptor;

  // PLY vertex indices are `int`.
  if(boost::num_vertices(skeleton) > static_cast<std::size_t>(INT_MAX))
    return false;

  const GT traits;
  internal::Stream_format_guard guard(os, internal::full_double_precision);

  os << "ply\n"
     << "format ascii 1.0\n"
     << "comment Point_set_skeletonization curve skeleton\n"
     << "element vertex " << boost::num_vertices(skeleton) << '\n'
     << "property double x\n"
     << "property double y\n"
     << "property double z\n"
     << "property double radius\n"
     << "element edge " << boost::num_edges(skeleton) << '\n'
     << "property int vertex1\n"
     << "property int vertex2\n"
     << "end_header\n";

  for(vertex_descriptor v : boost::make_iterator_range(boost::vertices(skeleton)))
  {
    const internal::Coordinates c = internal::point_coordinates(traits, skeleton[v].point);
    os << c[0] << ' ' << c[1] << ' ' << c[2] << ' ' << static_cast<double>(skeleton[v].radius) << '\n';
  }
  for(edge_descriptor e : boost::make_iterator_range(boost::edges(skeleton)))
    os << static_cast<int>(boost::source(e, skeleton)) << ' '
       << static_cast<int>(boost::target(e, skeleton)) << '\n';

  os.flush();
  return os.good();
}

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief writes `skeleton` to `os` as polylines, in the `.polylines.txt` format of the
/// examples of the \cgal Triangulated Surface Mesh Skeletonization package.
///
/// Each line is one polyline: the number `n` of its points, then `x y z` of each point.
/// The skeleton is split with `CGAL::split_graph_into_polylines()` at every vertex of degree
/// other than 2: an isolated vertex gives a polyline of one point, and a closed cycle repeats
/// its first point at the end. Self-loops are ignored and parallel edges are written once.
/// Coordinates are written with 17 significant digits. The format flags, precision and locale
/// of `os` are restored before returning.
///
/// \tparam GT a model of `PointSetSkeletonizationTraits` with `double` as `FT`
///
/// \param os the output stream
/// \param skeleton the skeleton to write
///
/// \returns `true` if the stream is in a good state after writing, `false` otherwise.
template <class GT>
bool write_polylines(std::ostream& os, const Skeleton<GT>& skeleton)
{
  internal::Stream_format_guard guard(os, internal::full_double_precision);
  internal::Polyline_text_visitor<GT> visitor(os, skeleton);
  CGAL::split_graph_into_polylines(skeleton, visitor);
  os.flush();
  return os.good();
}

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief writes the input points to `os` as an ASCII PLY file, each labelled with the skeleton
/// vertex that stands for it.
///
/// The file has an element `vertex` with the `double` properties `x`, `y`, `z` and the `int`
/// property `skeleton_vertex`: the index of the skeleton vertex whose `correspondence` lists
/// the point's position in `points`, or −1 if no vertex lists it. If several vertices list the
/// same position, the one with the largest index wins. The format flags, precision and locale
/// of `os` are restored before returning.
///
/// \tparam GT a model of `PointSetSkeletonizationTraits` with `double` as `FT`
/// \tparam PointRange a model of `ConstRange` whose iterator type is a `ForwardIterator`
/// \tparam PointMap a model of `ReadablePropertyMap` whose key type is the value type of the
///         iterator of `PointRange` and whose value type is `GT::Point_3`
///
/// \param os the output stream
/// \param points the input points, in the order that the correspondence refers to
/// \param point_map the property map giving the position of each element of `points`
/// \param skeleton the skeleton computed from `points`
///
/// \returns `true` if the stream is in a good state after writing, `false` otherwise
///          (or if the skeleton has more than `INT_MAX` vertices).
template <class GT, class PointRange, class PointMap>
bool write_correspondence_PLY(std::ostream& os,
                              const PointRange& points,
                              PointMap point_map,
                              const Skeleton<GT>& skeleton)
{
  typedef Skeleton<GT> Graph;
  typedef typename boost::graph_traits<Graph>::vertex_descriptor vertex_descriptor;

  if(boost::num_vertices(skeleton) > static_cast<std::size_t>(INT_MAX))
    return false;

  const std::size_t n = static_cast<std::size_t>(std::distance(points.begin(), points.end()));
  std::vector<int> label(n, -1);
  for(vertex_descriptor v : boost::make_iterator_range(boost::vertices(skeleton)))
    for(std::size_t i : skeleton[v].correspondence)
      if(i < n)
        label[i] = static_cast<int>(v);

  const GT traits;
  internal::Stream_format_guard guard(os, internal::full_double_precision);

  os << "ply\n"
     << "format ascii 1.0\n"
     << "comment Point_set_skeletonization point-to-skeleton correspondence\n"
     << "element vertex " << n << '\n'
     << "property double x\n"
     << "property double y\n"
     << "property double z\n"
     << "property int skeleton_vertex\n"
     << "end_header\n";

  std::size_t i = 0;
  for(auto it = points.begin(); it != points.end(); ++it, ++i)
  {
    const internal::Coordinates c = internal::point_coordinates(traits, get(point_map, *it));
    os << c[0] << ' ' << c[1] << ' ' << c[2] << ' ' << label[i] << '\n';
  }

  os.flush();
  return os.good();
}

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief writes to `os` an SVG picture of `skeleton` over `points`, in three orthographic views.
///
/// The views are side by side, each in a framed and labelled panel: "front" (x to the right,
/// y up, seen from +z), "side" (z to the right, y up, seen from −x) and "top" (x to the right,
/// z down, seen from +y). All panels use the same scale, which fits the largest extent of the
/// bounding box of the points and skeleton vertices.
/// The points are small grey dots, darker the nearer they are to the viewer; beyond
/// 20 000 points, every k-th point is drawn, for the smallest k that keeps at most 20 000.
/// Over them, each skeleton edge is a crimson `line` element, each endpoint (degree 1) a small
/// blue `circle` and each junction (degree at least 3) a larger orange `circle`. The `caption`
/// is written, escaped for XML, on a line below the panels. Screen coordinates are rounded to
/// 0.1 px. The output is SVG 1.1.
///
/// \tparam GT a model of `PointSetSkeletonizationTraits` with `double` as `FT`
/// \tparam PointRange a model of `ConstRange` whose iterator type is a `ForwardIterator`
/// \tparam PointMap a model of `ReadablePropertyMap` whose key type is the value type of the
///         iterator of `PointRange` and whose value type is `GT::Point_3`
///
/// \param os the output stream
/// \param points the input points
/// \param point_map the property map giving the position of each element of `points`
/// \param skeleton the skeleton to draw
/// \param caption the text below the panels, in UTF-8
///
/// \returns `true` if the stream is in a good state after writing, `false` otherwise.
template <class GT, class PointRange, class PointMap>
bool write_SVG(std::ostream& os,
               const PointRange& points,
               PointMap point_map,
               const Skeleton<GT>& skeleton,
               const std::string& caption)
{
  typedef typename boost::graph_traits<Skeleton<GT> >::vertex_descriptor vertex_descriptor;
  typedef internal::Coordinates Coordinates;

  const internal::Svg_layout layout;
  const std::size_t max_drawn_points = 20000;

  const GT traits;
  const double infinity = std::numeric_limits<double>::infinity();
  Coordinates box_min = {{ infinity, infinity, infinity }};
  Coordinates box_max = {{ -infinity, -infinity, -infinity }};

  std::vector<Coordinates> drawn;
  internal::collect_svg_points(points.begin(), points.end(), point_map, traits,
                               max_drawn_points, drawn, box_min, box_max);

  std::vector<Coordinates> vertex_coordinates;
  vertex_coordinates.reserve(boost::num_vertices(skeleton));
  for(vertex_descriptor v : boost::make_iterator_range(boost::vertices(skeleton)))
  {
    vertex_coordinates.push_back(internal::point_coordinates(traits, skeleton[v].point));
    internal::extend_box(vertex_coordinates.back(), box_min, box_max);
  }

  Coordinates box_center = {{ 0, 0, 0 }};
  double extent = 0;
  if(box_min[0] <= box_max[0]) // something to draw
    for(int k = 0; k < 3; ++k)
    {
      box_center[k] = (box_min[k] + box_max[k]) / 2;
      extent = (std::max)(extent, box_max[k] - box_min[k]);
    }
  const double scale = extent > 0 ? layout.drawing_size() / extent : 1;

  const internal::Svg_view views[3] = {
    { "front", "x right, y up", 0, 1, 1., 2, 1. },
    { "side", "z right, y up", 2, 1, 1., 0, -1. },
    { "top", "x right, z down", 0, 2, -1., 1, 1. }
  };

  internal::Stream_format_guard guard(os, 6);
  internal::write_svg_header(os, layout, caption);

  for(int p = 0; p < 3; ++p)
  {
    const double left = layout.panel_left(p);
    const double top = layout.margin;
    const internal::Svg_panel panel = { views[p],
                                        left + layout.panel_width / 2,
                                        top + layout.label_height + layout.panel_width / 2,
                                        box_center, scale };
    os << "<g class=\"view\">\n";
    internal::write_svg_panel_frame(os, layout, views[p], left, top);
    internal::write_svg_points(os, panel, drawn, box_min, box_max);
    internal::write_svg_skeleton(os, panel, skeleton, vertex_coordinates);
    os << "</g>\n";
  }

  os << "<text class=\"caption\"";
  internal::write_svg_attribute(os, "x", layout.margin);
  internal::write_svg_attribute(os, "y", layout.margin + layout.panel_height() + 0.75 * layout.caption_height);
  os << " font-family=\"sans-serif\" font-size=\"14\" fill=\"#202020\">";
  internal::write_xml_escaped(os, caption);
  os << "</text>\n</svg>\n";

  os.flush();
  return os.good();
}

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief writes a file through `writer`, so that `path` holds either its previous content or
/// the complete new one.
///
/// The output goes to a temporary file `path` + `".tmp"` + a unique suffix, in the same folder,
/// which is then renamed to `path`. On POSIX systems the rename atomically replaces an existing
/// file. If `writer` returns `false`, if a stream operation or the rename fails, or if `writer`
/// throws, the temporary file is removed and an existing file at `path` is left untouched;
/// an exception is rethrown after that cleanup. An existing `path` that is neither a regular
/// file nor a folder (a device such as `/dev/null` or `/dev/stdout`, a named pipe) is written
/// in place: a rename would replace the device by a regular file.
///
/// \tparam Writer a callable with the signature `bool(std::ostream&)`, e.g. a lambda that calls
///         `write_PLY()` and returns its result
///
/// \param path the file to write
/// \param writer the function that writes the content to the stream it is given
///
/// \returns `true` if the file was written and renamed to `path` (or written in place),
/// `false` otherwise.
template <class Writer>
bool write_file_atomically(const std::string& path, Writer&& writer)
{
  std::error_code status_error;
  const std::filesystem::file_status status = std::filesystem::status(path, status_error);
  if(!status_error && std::filesystem::exists(status) && !std::filesystem::is_regular_file(status)
     && !std::filesystem::is_directory(status))
  {
    std::ofstream device(path.c_str(), std::ios_base::out | std::ios_base::binary);
    if(!device.is_open())
      return false;
    const bool written = writer(static_cast<std::ostream&>(device));
    device.flush();
    return written && device.good();
  }

  // The suffix mixes a process-wide counter, the clock and a random number, so that two
  // writers, in this or another process, never share a temporary file.
  static std::atomic<unsigned long> counter(0);
  std::string temporary_path;
  for(int attempt = 0; ; ++attempt)
  {
    std::random_device device;
    const unsigned long long ticks = static_cast<unsigned long long>(
      std::chrono::steady_clock::now().time_since_epoch().count());
    temporary_path = path + ".tmp" + std::to_string(device()) + "_"
                     + std::to_string(counter++) + "_" + std::to_string(ticks % 1000000007ULL);
    std::ifstream probe(temporary_path.c_str());
    if(!probe.is_open())
      break;
    if(attempt == 16)
      return false;
  }

  std::ofstream out(temporary_path.c_str(), std::ios_base::out | std::ios_base::trunc | std::ios_base::binary);
  if(!out.is_open())
    return false;

  bool ok = false;
  try
  {
    ok = writer(static_cast<std::ostream&>(out));
    out.flush();
    ok = ok && out.good();
    out.close();
    ok = ok && !out.fail();
  }
  catch(...)
  {
    if(out.is_open())
      out.close();
    std::remove(temporary_path.c_str());
    throw;
  }

  if(out.is_open())
    out.close();
  if(ok && std::rename(temporary_path.c_str(), path.c_str()) == 0)
    return true;

  std::remove(temporary_path.c_str());
  return false;
}

} // namespace IO
} // namespace Point_set_skeletonization
} // namespace CGAL

#endif // CGAL_POINT_SET_SKELETONIZATION_IO_WRITE_SKELETON_H
