// Copyright (c) 2026 Point_set_skeletonization contributors.
// All rights reserved.
// This file is part of Point_set_skeletonization, a CGAL-style package (not part of CGAL).
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Point_set_skeletonization developers

#ifndef CGAL_POINT_SET_SKELETONIZATION_IO_READ_POINT_SET_H
#define CGAL_POINT_SET_SKELETONIZATION_IO_READ_POINT_SET_H

#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>
#include <CGAL/IO/OFF.h>
#include <CGAL/IO/PLY.h>
#include <CGAL/exceptions.h>

#include <boost/cstdint.hpp>

#include <algorithm>
#include <cctype>
#include <cstddef>
#include <exception>
#include <fstream>
#include <ios>
#include <istream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Point_set_skeletonization {
namespace IO {

/// \cond SKIP_IN_MANUAL
namespace internal {

// Puts the stream back where it was (and clears its state) when the check returns.
class Stream_position_guard
{
public:
  Stream_position_guard(std::istream& is, std::istream::pos_type position) : m_is(is), m_position(position) {}
  ~Stream_position_guard()
  {
    m_is.clear();
    m_is.seekg(m_position);
  }
  Stream_position_guard(const Stream_position_guard&) = delete;
  Stream_position_guard& operator=(const Stream_position_guard&) = delete;

private:
  std::istream& m_is;
  std::istream::pos_type m_position;
};

// Where a header check starts: the current position of `is`, or -1 with `error` set when the
// stream cannot be read or cannot be put back (`error` is cleared otherwise).
inline std::istream::pos_type check_start(std::istream& is, std::string& error)
{
  error.clear();
  if(!is)
  {
    error = "cannot read the stream";
    return std::istream::pos_type(-1);
  }
  const std::istream::pos_type start = is.tellg();
  if(start == std::istream::pos_type(-1)) error = "the stream is not seekable";
  return start;
}

// The number of bytes from the current position to the end of a seekable stream, or -1.
inline long long remaining_bytes(std::istream& is)
{
  is.clear();
  const std::istream::pos_type here = is.tellg();
  if(here == std::istream::pos_type(-1)) return -1;
  is.seekg(0, std::ios::end);
  const std::istream::pos_type end = is.tellg();
  is.clear();
  is.seekg(here);
  if(end == std::istream::pos_type(-1) || end < here) return -1;
  return static_cast<long long>(end - here);
}

// The name of a PLY scalar type as CGAL's reader maps it (int8 is char, float32 is float...)
// and its size in bytes; 0 for a type that CGAL 5.5's reader does not know.
inline std::size_t PLY_type_size(const std::string& type, std::string& canonical)
{
  static const char* const names[8][2] = { { "char", "int8" }, { "uchar", "uint8" },
                                           { "short", "int16" }, { "ushort", "uint16" },
                                           { "int", "int32" }, { "uint", "uint32" },
                                           { "float", "float32" }, { "double", "float64" } };
  static const std::size_t sizes[8] = { 1, 1, 2, 2, 4, 4, 4, 8 };
  for(int i = 0; i < 8; ++i)
    if(type == names[i][0] || type == names[i][1])
    {
      canonical = names[i][0];
      return sizes[i];
    }
  canonical.clear();
  return 0;
}

// A plain non-negative decimal integer (digits only); values beyond unsigned long long
// saturate to its largest value.
inline bool parse_count(const std::string& text, unsigned long long& value)
{
  if(text.empty() || text.find_first_not_of("0123456789") != std::string::npos) return false;
  value = 0;
  const unsigned long long largest = (std::numeric_limits<unsigned long long>::max)();
  for(char c : text)
  {
    const unsigned long long digit = static_cast<unsigned long long>(c - '0');
    value = value > (largest - digit) / 10 ? largest : value * 10 + digit;
  }
  return true;
}

struct PLY_property_declaration
{
  std::string name;
  std::string type;        // canonical scalar type, or "list"
  std::size_t bytes = 0;   // size of a scalar, or of the length of a list
  std::string size_type;   // of a list: canonical types of its length and of its values
  std::string index_type;
  std::size_t index_bytes = 0;
};

struct PLY_element_declaration
{
  std::string name;
  unsigned long long count;
  std::vector<PLY_property_declaration> properties;

  const PLY_property_declaration* property(const std::string& property_name) const
  {
    for(const PLY_property_declaration& p : properties)
      if(p.name == property_name) return &p;
    return nullptr;
  }
};

// The error of the x, y, z (or nx, ny, nz) properties of a vertex element, empty if they can
// be read: CGAL 5.5's Point_set_3 reader reads the three with the type of the first one found
// (float if one of x, y, z is a float, double otherwise; the normals with the type of the
// coordinates, double accepting float) and dereferences a null pointer on any other type.
inline std::string PLY_triple_error(const PLY_element_declaration& vertex, const char* const names[3],
                                    const std::string& which, const std::string& coordinate_type)
{
  const std::string& type = vertex.property(names[0])->type;
  for(int k = 1; k < 3; ++k)
    if(vertex.property(names[k])->type != type)
      return which + " of different types (CGAL's reader cannot read them)";
  if(type != "float" && type != "double")
    return which + " of type " + type + " (CGAL's reader reads float or double only)";
  if(coordinate_type == "float" && type == "double")
    return which + " of type double with x, y, z of type float (CGAL's reader cannot read them)";
  return std::string();
}

// Reads a value of the canonical PLY type `type` as CGAL's reader does (CGAL's own code) and
// returns it converted to std::size_t, as CGAL converts the length of a list.
inline std::size_t read_PLY_length(const ::CGAL::IO::internal::PLY_read_number& p, const std::string& type, std::istream& is)
{
  if(type == "char") return static_cast<std::size_t>(p.read<boost::int8_t>(is));
  if(type == "uchar") return static_cast<std::size_t>(p.read<boost::uint8_t>(is));
  if(type == "short") return static_cast<std::size_t>(p.read<boost::int16_t>(is));
  if(type == "ushort") return static_cast<std::size_t>(p.read<boost::uint16_t>(is));
  if(type == "int") return static_cast<std::size_t>(p.read<boost::int32_t>(is));
  return static_cast<std::size_t>(p.read<boost::uint32_t>(is));  // "uint"
}

template <typename Type>
void skip_PLY_values(const ::CGAL::IO::internal::PLY_read_number& p, std::size_t n, std::istream& is)
{
  for(std::size_t i = 0; i < n && is; ++i) p.read<Type>(is);
}

inline void skip_PLY_values(const ::CGAL::IO::internal::PLY_read_number& p, const std::string& type, std::size_t n, std::istream& is)
{
  if(type == "char") skip_PLY_values<boost::int8_t>(p, n, is);
  else if(type == "uchar") skip_PLY_values<boost::uint8_t>(p, n, is);
  else if(type == "short") skip_PLY_values<boost::int16_t>(p, n, is);
  else if(type == "ushort") skip_PLY_values<boost::uint16_t>(p, n, is);
  else if(type == "int") skip_PLY_values<boost::int32_t>(p, n, is);
  else if(type == "uint") skip_PLY_values<boost::uint32_t>(p, n, is);
  else if(type == "float") skip_PLY_values<float>(p, n, is);
  else skip_PLY_values<double>(p, n, is);
}

// CGAL 5.5's reader resizes a vector to the length of each list before reading its values:
// this reads the data as CGAL's reader does (its own PLY_reader and value readers), up to the
// last element that has a list property, and checks each length against the bytes after the
// header (`remaining`). The stream must be at the start of the file, and the header must have
// passed the checks of check_PLY_header(), so that CGAL's reader declares the same elements
// and properties as `elements`. A read that fails stops the walk: CGAL's reader fails there too.
inline bool check_PLY_list_lengths(std::istream& is, const std::vector<PLY_element_declaration>& elements,
                                   bool binary, unsigned long long remaining, std::string& error)
{
  std::size_t end = 0;  // one past the last element with a list
  for(std::size_t i = 0; i < elements.size(); ++i)
    for(const PLY_property_declaration& p : elements[i].properties)
      if(p.type == "list") end = i + 1;
  if(end == 0) return true;

  ::CGAL::IO::internal::PLY_reader reader(false);
  if(!reader.init(is) || reader.number_of_elements() != elements.size()) return true;
  for(std::size_t i = 0; i < end; ++i)
  {
    const PLY_element_declaration& declared = elements[i];
    ::CGAL::IO::internal::PLY_element& element = reader.element(i);
    if(element.number_of_properties() != declared.properties.size()) return true;
    bool has_list = false;
    unsigned long long item_bytes = 0;
    for(const PLY_property_declaration& p : declared.properties)
    {
      has_list = has_list || p.type == "list";
      item_bytes += p.bytes;
    }
    if(binary && !has_list)
    {
      // the count was checked against `remaining`: no overflow
      is.ignore(static_cast<std::streamsize>(declared.count * item_bytes));
      if(!is) return true;
      continue;
    }
    for(unsigned long long j = 0; j < declared.count; ++j)
      for(std::size_t k = 0; k < declared.properties.size(); ++k)
      {
        const PLY_property_declaration& p = declared.properties[k];
        const ::CGAL::IO::internal::PLY_read_number& property = *element.property(k);
        if(p.type != "list")
          property.get(is);
        else
        {
          const std::size_t length = read_PLY_length(property, p.size_type, is);
          if(!is) return true;
          const unsigned long long at_most = binary ? remaining / p.index_bytes : (remaining + 1) / 2;
          if(length > at_most)
          {
            error = "a list '" + p.name + "' of element '" + declared.name + "' announces " +
                    std::to_string(length) + " values but the file holds at most " + std::to_string(at_most);
            return false;
          }
          if(binary)
            is.ignore(static_cast<std::streamsize>(length * p.index_bytes));
          else
            skip_PLY_values(property, p.index_type, length, is);
        }
        if(!is) return true;
      }
  }
  return true;
}

// Reads the declaration of a property (the words after "property") of line `line_number`.
inline bool read_PLY_property(std::istringstream& words, std::size_t line_number,
                              PLY_property_declaration& property, std::string& error)
{
  std::string type;
  words >> type;
  if(type == "list")
  {
    std::string size_type, index_type;
    words >> size_type >> index_type >> property.name;
    property.type = "list";
    property.bytes = PLY_type_size(size_type, property.size_type);
    // CGAL's reader knows lists whose length is an integer type
    if(property.bytes == 0 || property.size_type == "float" || property.size_type == "double")
    {
      error = "unknown type of list length '" + size_type + "' (line " + std::to_string(line_number) + ")";
      return false;
    }
    property.index_bytes = PLY_type_size(index_type, property.index_type);
    if(property.index_bytes == 0)
    {
      error = "unknown property type '" + index_type + "' (line " + std::to_string(line_number) + ")";
      return false;
    }
  }
  else
  {
    words >> property.name;
    property.bytes = PLY_type_size(type, property.type);
    if(property.bytes == 0)
    {
      error = "unknown property type '" + type + "' (line " + std::to_string(line_number) + ")";
      return false;
    }
  }
  if(property.name.empty())
  {
    error = "property without a name (line " + std::to_string(line_number) + ")";
    return false;
  }
  return true;
}

// Reads the header up to end_header: the format and the declared elements with their properties.
inline bool read_PLY_declarations(std::istream& is, std::vector<PLY_element_declaration>& elements,
                                  bool& binary, std::string& error)
{
  bool end_found = false;
  std::string line;
  std::size_t line_number = 0;
  while(!end_found && std::getline(is, line))
  {
    ++line_number;
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if(line_number == 1)
    {
      if(keyword != "ply")
      {
        error = "not a PLY file (the first line is not \"ply\")";
        return false;
      }
      continue;
    }
    if(line_number == 2)
    {
      std::string format, version;
      words >> format >> version;
      if(keyword != "format" || version.empty() ||
         (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian"))
      {
        error = "the second line of the PLY header is not \"format ascii|binary_little_endian|binary_big_endian VERSION\"";
        return false;
      }
      binary = format != "ascii";
      continue;
    }
    if(keyword == "element")
    {
      std::string name, count;
      words >> name >> count;
      PLY_element_declaration element;
      element.name = name;
      if(name.empty() || !parse_count(count, element.count))
      {
        error = "the count of element '" + name + "' is not a non-negative integer: '" + count + "'";
        return false;
      }
      elements.push_back(element);
    }
    else if(keyword == "property")
    {
      if(elements.empty())
      {
        error = "property before any element (line " + std::to_string(line_number) + ")";
        return false;
      }
      PLY_property_declaration property;
      if(!read_PLY_property(words, line_number, property, error)) return false;
      elements.back().properties.push_back(property);
    }
    else if(keyword == "end_header")
      end_found = true;
    // comment, obj_info and other lines are ignored, as CGAL's reader does
  }
  if(line_number == 0)
  {
    error = "not a PLY file (empty)";
    return false;
  }
  if(!end_found)
  {
    error = "the PLY header has no end_header line";
    return false;
  }
  return true;
}

// The vertex element, if there is exactly one and CGAL's reader can read its coordinates and
// normals; null otherwise, with `error` set.
inline const PLY_element_declaration* checked_PLY_vertex_element(const std::vector<PLY_element_declaration>& elements,
                                                                 std::string& error)
{
  const PLY_element_declaration* vertex = nullptr;
  for(const PLY_element_declaration& e : elements)
    if(e.name == "vertex" || e.name == "vertices")
    {
      if(vertex != nullptr)
      {
        error = "more than one vertex element";
        return nullptr;
      }
      vertex = &e;
    }
  if(vertex == nullptr)
  {
    error = "no vertex element";
    return nullptr;
  }
  static const char* const coordinates[3] = { "x", "y", "z" };
  static const char* const normals[3] = { "nx", "ny", "nz" };
  std::string missing;
  for(const char* name : coordinates)
    if(vertex->property(name) == nullptr) missing += missing.empty() ? name : std::string(", ") + name;
  if(!missing.empty())
  {
    error = "no x, y, z properties in the vertex element (missing: " + missing + ")";
    return nullptr;
  }
  error = PLY_triple_error(*vertex, coordinates, "x, y, z", std::string());
  if(error.empty() && vertex->property("nx") && vertex->property("ny") && vertex->property("nz"))
    error = PLY_triple_error(*vertex, normals, "nx, ny, nz", vertex->property("x")->type);
  if(!error.empty()) return nullptr;
  // CGAL's reader finds a repeated name's first property, and dereferences a null pointer when
  // the other one has another type
  for(std::size_t i = 0; i < vertex->properties.size(); ++i)
    for(std::size_t j = 0; j < i; ++j)
      if(vertex->properties[i].name == vertex->properties[j].name)
      {
        error = "property '" + vertex->properties[i].name + "' twice in the vertex element";
        return nullptr;
      }
  return vertex;
}

// Whether the count of every element fits in the `remaining` bytes after the header.
inline bool check_PLY_counts(const std::vector<PLY_element_declaration>& elements, const PLY_element_declaration* vertex,
                             bool binary, unsigned long long remaining, std::string& error)
{
  for(const PLY_element_declaration& e : elements)
  {
    unsigned long long at_most = 0;
    if(binary)
    {
      unsigned long long bytes = 0;
      for(const PLY_property_declaration& p : e.properties) bytes += p.bytes;
      at_most = remaining / (std::max)(bytes, 1ull);
    }
    else
      at_most = (remaining + 1) / (2 * (std::max)(e.properties.size(), std::size_t(1)));
    if(e.count > at_most)
    {
      const std::string what = &e == vertex ? std::string(" vertices") : " items of element '" + e.name + "'";
      error = "the header announces " + std::to_string(e.count) + what + " but the file holds at most " +
              std::to_string(at_most);
      return false;
    }
  }
  return true;
}

inline std::string to_lower(std::string text)
{
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return text;
}

inline std::string to_upper(std::string text)
{
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return char(std::toupper(c)); });
  return text;
}

// OFF, NOFF, COFF, CNOFF, STOFF, ...: the signatures of CGAL's OFF readers end with "OFF"
inline bool is_OFF_signature(const std::string& word)
{
  return word.size() >= 3 && word.compare(word.size() - 3, 3, "OFF") == 0;
}

// the first word of the first line that is not empty or a comment; the stream is left where it was
inline std::string OFF_signature(std::istream& is)
{
  const std::istream::pos_type start = is.tellg();
  std::string line, word;
  while(std::getline(is, line))
  {
    if(line.empty() || line[0] == '#') continue;
    std::istringstream(line) >> word;
    break;
  }
  is.clear();
  is.seekg(start);
  return word;
}

} // namespace internal
/// \endcond

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief checks the header of a PLY file for the malformations that make the PLY reader of
/// \cgal 5.5 crash or allocate without bound, before `CGAL::IO::read_PLY()` reads the file.
///
/// The header is read from `is`, which must be seekable and positioned at the start of the
/// file; `is` is put back at that position (and its state cleared) before returning, so that
/// `CGAL::IO::read_PLY()` can then read it. The header is acceptable when:
/// - the first line is `ply` and the second `format ascii`, `format binary_little_endian` or
///   `format binary_big_endian`, followed by a version, and a line `end_header` ends it;
/// - every `property` line follows an `element` line (\cgal 5.5 calls `back()` on its empty
///   vector of elements otherwise), and names a type that \cgal's reader knows (`char`,
///   `uchar`, `short`, `ushort`, `int`, `uint`, `float`, `double` or their `int8` ... `float64`
///   names, and lists of these);
/// - the count of every element is a plain non-negative integer;
/// - there is exactly one element `vertex` (or `vertices`), it has the properties `x`, `y` and
///   `z`, of one same type, `float` or `double`, and no property twice; if it has `nx`, `ny`
///   and `nz`, they are of one same type, `float` or `double`, and not `double` when the
///   coordinates are `float` (for any other combination the reader of \cgal 5.5 dereferences a
///   null pointer);
/// - the count of every element fits in the bytes after the header (the vertex count is what
///   \cgal reserves memory for before reading): for a binary file, count times the size of an
///   item (the sum of the sizes of its properties, a list counting the size of its length only)
///   is at most the number of bytes after the header; for an ASCII file, each value takes at
///   least a digit and a separator, so count times the number of properties times 2 is at most
///   that number of bytes plus one (the last value needs no separator).
///
/// When an element has a list property, \cgal's reader also resizes a vector to the length of
/// each list before reading its values: the data are then read as \cgal reads them, up to the
/// last element that has a list, and each length is checked in the same way (its values take at
/// least their size each in a binary file, two bytes each in an ASCII file). Files without a list
/// property (point clouds) are not read beyond their header.
///
/// \param is the input stream, opened with `std::ios::binary` for a binary file
/// \param error set to the reason why the header is not acceptable, cleared otherwise
///
/// \returns `true` if the header is acceptable, `false` otherwise.
inline bool check_PLY_header(std::istream& is, std::string& error)
{
  const std::istream::pos_type start = internal::check_start(is, error);
  if(!error.empty()) return false;
  internal::Stream_position_guard restore(is, start);

  std::vector<internal::PLY_element_declaration> elements;
  bool binary = false;
  if(!internal::read_PLY_declarations(is, elements, binary, error)) return false;
  const internal::PLY_element_declaration* vertex = internal::checked_PLY_vertex_element(elements, error);
  if(vertex == nullptr) return false;

  // the counts against the bytes after the header
  const long long remaining = internal::remaining_bytes(is);
  if(remaining < 0)
  {
    error = "the stream is not seekable";
    return false;
  }
  if(!internal::check_PLY_counts(elements, vertex, binary, static_cast<unsigned long long>(remaining), error))
    return false;

  // the lengths of the lists, in the data
  is.clear();
  is.seekg(start);
  return internal::check_PLY_list_lengths(is, elements, binary, static_cast<unsigned long long>(remaining), error);
}

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief checks the header of an OFF file for a vertex count that the file cannot hold.
///
/// If the first line that is neither empty nor a comment is an OFF signature (`OFF`, `NOFF`,
/// `COFF` and the other words ending with `OFF`), and the next such line starts with a plain
/// non-negative vertex count, the count must be at most the size of the file divided by 6
/// (three values, each of a digit and a separator): such a file is truncated, and \cgal's
/// polygon soup reader (which reads the vertices of `COFF` files) would reserve memory for the
/// count. Any other content is left to `CGAL::IO::read_OFF()`. `is` must be seekable and positioned at the start of the file; it
/// is put back at that position (and its state cleared) before returning.
///
/// \param is the input stream
/// \param error set to the reason why the header is not acceptable, cleared otherwise
///
/// \returns `true` if the header is acceptable, `false` otherwise.
inline bool check_OFF_header(std::istream& is, std::string& error)
{
  const std::istream::pos_type start = internal::check_start(is, error);
  if(!error.empty()) return false;
  internal::Stream_position_guard restore(is, start);
  const long long size = internal::remaining_bytes(is);
  if(size < 0)
  {
    error = "the stream is not seekable";
    return false;
  }

  std::string line, signature;
  while(std::getline(is, line))
  {
    if(line.empty() || line[0] == '#') continue;  // as CGAL's point reader does
    std::istringstream words(line);
    if(signature.empty())
    {
      words >> signature;
      if(!internal::is_OFF_signature(signature)) return true;
      continue;
    }
    std::string count_text;
    words >> count_text;
    unsigned long long count = 0;
    if(!internal::parse_count(count_text, count)) return true;
    const unsigned long long at_most = static_cast<unsigned long long>(size) / 6;
    if(count > at_most)
    {
      error = "the header announces " + std::to_string(count) + " vertices but the file holds at most " +
              std::to_string(at_most);
      return false;
    }
    return true;
  }
  return true;
}

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief reads a point set from a stream in the format `format`, without crashing on the
/// malformed PLY headers that make the reader of \cgal 5.5 crash.
///
/// This function exists because of the PLY reader of \cgal 5.5 (`CGAL::IO::read_PLY()`, used by
/// `CGAL::IO::read_point_set()`), which dereferences a null pointer on a `property` line before
/// any `element` line and on coordinates or normals of different types, and reserves memory for
/// whatever vertex count the header announces (billions of vertices throw `std::bad_alloc`).
/// For `"ply"` the header is first checked with `check_PLY_header()`, for `"off"` with
/// `check_OFF_header()`; then \cgal's reader of the format (`CGAL::IO::read_PLY()`,
/// `CGAL::IO::read_OFF()` or `CGAL::IO::read_XYZ()`) reads the points (an OFF file other than
/// `OFF` or `NOFF`, such as the `COFF` of a mesh with colours, through the polygon soup reader
/// of `CGAL::IO::read_OFF()`: its vertices), and an exception that it
/// throws (such as `std::bad_alloc`) is caught and reported in `error`, except the
/// `CGAL::Failure_exception` of a failed assertion of \cgal, which is rethrown. The normals of the file, if any, are in the normal
/// map of `points`, as with `CGAL::IO::read_point_set()`.
///
/// \tparam Point the point type of the point set
/// \tparam Vector the vector type of the point set
///
/// \param is the input stream, seekable, positioned at the start of the file, and opened with
///        `std::ios::binary` for a binary PLY file
/// \param format `"ply"`, `"off"`, `"xyz"` or `"pwn"` (in lower case)
/// \param points the point set to which the points are added (on failure, it may hold part of
///        them)
/// \param error set to the reason of a failure, cleared on success
///
/// \returns `true` if the points were read, `false` otherwise.
template <typename Point, typename Vector>
bool read_point_set(std::istream& is, const std::string& format, CGAL::Point_set_3<Point, Vector>& points,
                    std::string& error)
{
  error.clear();
  try
  {
    bool ok = false;
    if(format == "ply")
    {
      if(!check_PLY_header(is, error)) return false;
      ok = ::CGAL::IO::read_PLY(is, points);
    }
    else if(format == "off")
    {
      if(!check_OFF_header(is, error)) return false;
      const std::string signature = internal::OFF_signature(is);
      if(signature == "OFF" || signature == "NOFF")
        ok = ::CGAL::IO::read_OFF(is, points);
      else
      {
        // CGAL's point reader takes OFF and NOFF only; the vertices of meshes with colours
        // (COFF) or texture coordinates come through its polygon soup reader
        std::vector<Point> vertices;
        std::vector<std::vector<std::size_t> > faces;
        ok = ::CGAL::IO::read_OFF(is, vertices, faces, ::CGAL::parameters::verbose(false));
        for(const Point& p : vertices) points.insert(p);
      }
    }
    else if(format == "xyz" || format == "pwn")
      ok = ::CGAL::IO::read_XYZ(is, points);
    else
    {
      error = "unknown format '" + format + "' (a PLY, XYZ, OFF or PWN point cloud is expected)";
      return false;
    }
    if(!ok)
    {
      const std::string name = internal::to_upper(format);
      error = "CGAL's " + name + " reader failed (not a " + name + " point cloud, or a truncated one)";
    }
    return ok;
  }
  catch(const ::CGAL::Failure_exception&)
  {
    throw;  // a failed assertion of CGAL is a bug, not an answer about the file
  }
  catch(const std::exception& e)
  {
    error = std::string("CGAL's reader threw: ") + e.what();
    return false;
  }
}

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief reads a point set from the file `filename`, without crashing on the malformed PLY
/// headers that make the reader of \cgal 5.5 crash.
///
/// Replaces `CGAL::IO::read_point_set(filename, points)` (see the stream version of this
/// function for the crashes of \cgal 5.5 that it avoids): the format is given by the
/// extension of `filename`, in any case: `.ply`, `.off`, `.xyz` or `.pwn`.
///
/// \tparam Point the point type of the point set
/// \tparam Vector the vector type of the point set
///
/// \param filename the name of the input file
/// \param points the point set to which the points are added (on failure, it may hold part of
///        them)
/// \param error set to the reason of a failure, cleared on success
///
/// \returns `true` if the points were read, `false` otherwise.
template <typename Point, typename Vector>
bool read_point_set(const std::string& filename, CGAL::Point_set_3<Point, Vector>& points, std::string& error)
{
  const std::string::size_type dot = filename.rfind('.');
  const std::string::size_type slash = filename.find_last_of("/\\");
  const std::string format = dot == std::string::npos || (slash != std::string::npos && dot < slash)
                               ? std::string() : internal::to_lower(filename.substr(dot + 1));
  if(format != "ply" && format != "off" && format != "xyz" && format != "pwn")
  {
    error = "unknown extension (a PLY, XYZ, OFF or PWN point cloud is expected)";
    return false;
  }
  std::ifstream is(filename, std::ios::binary);
  if(!is)
  {
    error = "cannot open the file";
    return false;
  }
  return read_point_set(is, format, points, error);
}

} // namespace IO
} // namespace Point_set_skeletonization
} // namespace CGAL

#endif // CGAL_POINT_SET_SKELETONIZATION_IO_READ_POINT_SET_H
