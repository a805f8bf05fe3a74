# Standalone documentation build: `cmake --build <build> --target doc` writes the HTML manual
# to <build>/doc/Point_set_skeletonization/html/index.html.
#
# The `\cgal...` commands of the documentation are Doxygen aliases that CGAL defines in its own
# documentation build (Documentation/doc/resources/<version>/BaseDoxyfile.in), which is not
# installed with the library. This file therefore writes a small set of defaults that defines
# the aliases we use, and configures `Doxyfile.in` (kept in CGAL's form, so that the package can
# later be built by CGAL's documentation system) against them. Any Doxygen warning fails the
# target, and the number of warnings is printed.
#
# Input: the results of find_package(Doxygen OPTIONAL_COMPONENTS dot) in the top-level file.

set(PSS_DOC_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
set(PSS_DOC_BINARY_DIR "${CMAKE_CURRENT_BINARY_DIR}")
get_filename_component(PSS_SOURCE_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)

# The variables that Doxyfile.in uses, with the names of CGAL's documentation build.
set(CGAL_DOC_PACKAGE_DEFAULTS "${PSS_DOC_BINARY_DIR}/Doxyfile_standalone_defaults")
set(CGAL_PACKAGE_INCLUDE_DIR "${PSS_SOURCE_ROOT}/include")
if(CGAL_VERSION)
  set(CGAL_DOC_VERSION "${CGAL_VERSION}")
else()
  set(CGAL_DOC_VERSION "5.5")
endif()

set(PSS_DOC_VERSION "${PROJECT_VERSION}")

# \cgalCite{key}: CGAL's documentation build resolves the keys with its BibTeX file, which
# Doxygen reads through bibtex and perl. The standalone manual cites one work and writes its
# reference by hand in the Bibliography section; the citation reads "[Hu et al. 2020]" and links
# there. Any other key fails the configuration, so that no citation renders as a raw key.
set(PSS_DOC_CITATION_KEY "cgal:skeleton-hybrid-feature-points")
set(PSS_DOC_CITATION_LABEL "Hu et al. 2020")
file(GLOB_RECURSE PSS_DOC_CITING_FILES "${PSS_DOC_DIR}/*.txt" "${PSS_SOURCE_ROOT}/include/CGAL/*.h")
list(FILTER PSS_DOC_CITING_FILES EXCLUDE REGEX "/CMakeLists\\.txt$")
foreach(file IN LISTS PSS_DOC_CITING_FILES)
  file(STRINGS "${file}" citing REGEX "\\\\cgalCite{")
  foreach(line IN LISTS citing)
    string(REGEX MATCHALL "\\\\cgalCite{[^}]*}" cites "${line}")
    foreach(cite IN LISTS cites)
      if(NOT cite STREQUAL "\\cgalCite{${PSS_DOC_CITATION_KEY}}")
        message(FATAL_ERROR "${file}: ${cite}: the standalone manual has a reference for ${PSS_DOC_CITATION_KEY} only (doc/Point_set_skeletonization/CMakeLists.txt)")
      endif()
    endforeach()
  endforeach()
endforeach()

if(TARGET Doxygen::dot OR DOXYGEN_DOT_FOUND)
  set(PSS_DOC_HAVE_DOT YES)
  get_filename_component(PSS_DOC_DOT_PATH "${DOXYGEN_DOT_EXECUTABLE}" DIRECTORY)
else()
  set(PSS_DOC_HAVE_DOT NO)
endif()

# Pages that stand in for the parts of CGAL's manual that we link to (named parameters,
# packages, licences). In CGAL's own build these anchors exist; here they point to the online
# manual of the CGAL version we build against.
set(PSS_DOC_CGAL_URL "https://doc.cgal.org/${CGAL_DOC_VERSION}")
file(WRITE "${PSS_DOC_BINARY_DIR}/cgal_links.txt" "/*!
\\page PkgCGALLinks Links to the CGAL Manual

This package is built on \\cgal; the references below lead to the online manual of
\\cgal ${CGAL_DOC_VERSION}.

\\section bgl_namedparameters Named Parameters
<a href=\"${PSS_DOC_CGAL_URL}/BGL/group__bgl__namedparameters.html\">Named parameters</a>
in the \\cgal manual.

\\section licensesGPL GPL
<a href=\"${PSS_DOC_CGAL_URL}/Manual/license.html\">License</a> in the \\cgal manual:
this package includes GPL packages of \\cgal and is itself distributed under the GPL, version 3 or later.

\\section PkgSolverInterface CGAL and Solvers
<a href=\"${PSS_DOC_CGAL_URL}/Solver_interface/index.html\">CGAL and Solvers</a>.

\\section PkgPointSet3 3D Point Set
<a href=\"${PSS_DOC_CGAL_URL}/Point_set_3/index.html\">3D Point Set</a>.

\\section PkgPointSetProcessing3 Point Set Processing
<a href=\"${PSS_DOC_CGAL_URL}/Point_set_processing_3/index.html\">Point Set Processing</a>.

\\section PkgSurfaceMeshSkeletonization Triangulated Surface Mesh Skeletonization
<a href=\"${PSS_DOC_CGAL_URL}/Surface_mesh_skeletonization/index.html\">Triangulated Surface Mesh Skeletonization</a>.

\\section PkgJetFitting3 Estimation of Local Differential Properties of Point-Sampled Surfaces
<a href=\"${PSS_DOC_CGAL_URL}/Jet_fitting_3/index.html\">Estimation of Local Differential Properties of Point-Sampled Surfaces</a>.

\\section PkgSpatialSearchingD dD Spatial Searching
<a href=\"${PSS_DOC_CGAL_URL}/Spatial_searching/index.html\">dD Spatial Searching</a>.

\\section PkgKernel23 2D and 3D Linear Geometry Kernel
<a href=\"${PSS_DOC_CGAL_URL}/Kernel_23/index.html\">2D and 3D Linear Geometry Kernel</a>.

\\section PkgBGL CGAL and the Boost Graph Library
<a href=\"${PSS_DOC_CGAL_URL}/BGL/index.html\">CGAL and the Boost Graph Library</a>.

\\section PkgPropertyMap CGAL and Boost Property Maps
<a href=\"${PSS_DOC_CGAL_URL}/Property_map/index.html\">CGAL and Boost Property Maps</a>.
*/
")

# A few rules for the HTML classes that the aliases emit.
file(WRITE "${PSS_DOC_BINARY_DIR}/pss_doc.css" "
div.CGALAdvanced { border: 1px solid #d0a000; background: #fffbea; padding: 0.3em 0.8em; margin: 0.5em 0; }
div.CGALAdvanced > div:first-child { font-weight: bold; color: #806000; }
div.cgal_figure_caption { text-align: center; font-style: italic; margin: 0.3em 2em 1em; }
div.PkgDescription { margin: 0.5em 0 1em; }
div.PkgAuthors { font-style: italic; }
table.cgal_named_parameters td { vertical-align: top; }
")

# The standalone defaults. They play the part of CGAL's BaseDoxyfile and package defaults.
# Bracket arguments keep the backslashes of the aliases as they are; the few ${...} inside
# them are substituted by string(CONFIGURE) below.
set(PSS_DOC_DEFAULTS [==[
# Generated by doc/Point_set_skeletonization/CMakeLists.txt: do not edit.
DOXYFILE_ENCODING      = UTF-8
PROJECT_BRIEF          = "A CGAL-style package for CGAL 5.5 and 6.0 (not part of CGAL)"
OUTPUT_DIRECTORY       = ${PSS_DOC_BINARY_DIR}
CREATE_SUBDIRS         = NO
GENERATE_HTML          = YES
HTML_OUTPUT            = html
HTML_EXTRA_STYLESHEET  = ${PSS_DOC_BINARY_DIR}/pss_doc.css
GENERATE_TREEVIEW      = YES
GENERATE_LATEX         = NO
GENERATE_XML           = NO
GENERATE_TAGFILE       = ${PSS_DOC_BINARY_DIR}/Point_set_skeletonization.tag
SEARCHENGINE           = YES
HAVE_DOT               = ${PSS_DOC_HAVE_DOT}
DOT_PATH               = ${PSS_DOC_DOT_PATH}
CLASS_GRAPH            = YES
COLLABORATION_GRAPH    = NO
GROUP_GRAPHS           = NO
INCLUDE_GRAPH          = NO
INCLUDED_BY_GRAPH      = NO
DIRECTORY_GRAPH        = NO

INPUT                  = ${PSS_DOC_DIR} ${PSS_DOC_BINARY_DIR}/cgal_links.txt
FILE_PATTERNS          = *.txt *.h
RECURSIVE              = YES
EXCLUDE                = ${PSS_DOC_DIR}/CMakeLists.txt ${PSS_DOC_DIR}/fig
EXCLUDE_SYMBOLS        = internal *::internal *::internal::* CGAL::internal_np *::internal_np *::internal_np::*
EXTENSION_MAPPING      = txt=C++
EXAMPLE_PATH           = ${PSS_SOURCE_ROOT}/examples
IMAGE_PATH             = ${PSS_DOC_DIR}/fig
STRIP_FROM_PATH        = ${PSS_SOURCE_ROOT}/include ${PSS_DOC_DIR}
STRIP_FROM_INC_PATH    = ${PSS_SOURCE_ROOT}/include
FULL_PATH_NAMES        = YES
SHOW_INCLUDE_FILES     = YES
SHOW_FILES             = NO
SHOW_USED_FILES        = NO
SHOW_NAMESPACES        = YES

ENABLE_PREPROCESSING   = YES
MACRO_EXPANSION        = YES
EXPAND_ONLY_PREDEF     = YES
SEARCH_INCLUDES        = NO
PREDEFINED             = DOXYGEN_RUNNING CGAL_EIGEN3_ENABLED

JAVADOC_AUTOBRIEF      = YES
QT_AUTOBRIEF           = YES
MULTILINE_CPP_IS_BRIEF = NO
INHERIT_DOCS           = NO
BUILTIN_STL_SUPPORT    = YES
DISTRIBUTE_GROUP_DOC   = NO
SUBGROUPING            = NO
EXTRACT_ALL            = NO
EXTRACT_PRIVATE        = NO
EXTRACT_STATIC         = YES
EXTRACT_LOCAL_CLASSES  = NO
EXTRACT_ANON_NSPACES   = NO
HIDE_UNDOC_MEMBERS     = NO
HIDE_UNDOC_CLASSES     = NO
HIDE_FRIEND_COMPOUNDS  = YES
HIDE_SCOPE_NAMES       = NO
INTERNAL_DOCS          = NO
SORT_MEMBER_DOCS       = NO
SORT_BRIEF_DOCS        = NO
ENABLED_SECTIONS       =
TOC_INCLUDE_HEADINGS   = 0
AUTOLINK_SUPPORT       = YES
MARKDOWN_SUPPORT       = YES
USE_MATHJAX            = NO

QUIET                  = YES
WARNINGS               = YES
WARN_IF_UNDOCUMENTED   = YES
WARN_IF_DOC_ERROR      = YES
WARN_IF_INCOMPLETE_DOC = YES
WARN_NO_PARAMDOC       = NO
WARN_AS_ERROR          = FAIL_ON_WARNINGS
WARN_FORMAT            = "$file:$line: $text"
WARN_LOGFILE           = ${PSS_DOC_BINARY_DIR}/doxygen_warnings.log

# The \cgal... commands, after CGAL's BaseDoxyfile (Doxygen 1.9), simplified for a
# standalone manual without CGAL's scripts and style sheets. CGAL numbers the figures with a
# script; here a caption starts with "Figure:" and \cgalFigureRef links with the text "figure".
ALIASES                = "cgal=%CGAL" \
                         "CC=C++" \
                         "cpp=C++" \
                         "eigen=Eigen" \
                         "boost=Boost" \
                         "bgl=BGL" \
                         "tbb=TBB" \
                         "cgalCite{1}=<!-- -->\ref PSSkelSecBibliography \"[${PSS_DOC_CITATION_LABEL}]\"" \
                         "cgalExample{1}=<b>File</b> \ref \1 ^^ \include \1" \
                         "cgalFigureAnchor{1}=\anchor fig__\1" \
                         "cgalFigureRef{1}=\ref fig__\1 \"figure\"" \
                         "cgalFigureBegin{2}=\anchor fig__\1 ^^ \image html \2 ^^ \htmlonly[block] <div class=\"cgal_figure_caption\"> \endhtmlonly ^^ <b>Figure:</b>" \
                         "cgalFigureBegin{3}=\anchor fig__\1 ^^ <center> <table border=\"0\"> <tr> <td> \image html \2 ^^ </td> <td> \image html \3 ^^ </td> </tr> </table> </center> \htmlonly[block] <div class=\"cgal_figure_caption\"> \endhtmlonly ^^ <b>Figure:</b>" \
                         "cgalFigureEnd=\htmlonly[block] </div> \endhtmlonly <br>" \
                         "cgalConcept=\details <b>Concept</b> ^^ \brief" \
                         "cgalRefines=\xrefitem refines \"Refines\" \"Refinement Relationships\"" \
                         "cgalModels=\xrefitem models \"Is Model Of\" \"Is Model Relationships\"" \
                         "cgalHasModel=\xrefitem hasModels \"Has Models\" \"Has Model Relationships\"" \
                         "cgalAdvancedBegin=^^ \htmlonly[block] <div class=\"CGALAdvanced\"> <div>Advanced</div> \endhtmlonly ^^" \
                         "cgalAdvancedEnd=\noop ^^ \htmlonly[block] </div> \endhtmlonly" \
                         "cgalAdvancedFunction=This is an advanced function." \
                         "cgalAdvancedClass=This is an advanced class." \
                         "cgalAdvancedType=This is an advanced type." \
                         "cgalPkgDescriptionBegin{2}=\anchor \2 ^^ <h2>\1</h2>" \
                         "cgalPkgDescriptionEnd=" \
                         "cgalPkgPicture{1}=<div class=\"PkgImage\"> ^^ \image html \1 ^^ </div>" \
                         "cgalPkgSummaryBegin=<div class=\"PkgSummary\">" \
                         "cgalPkgSummaryEnd=</div>" \
                         "cgalPkgShortInfoBegin=<div class=\"PkgShortInfo\">" \
                         "cgalPkgShortInfoEnd=</div>" \
                         "cgalPkgAuthor{1}=<div class=\"PkgAuthors\">\1</div>" \
                         "cgalPkgAuthors{1}=<div class=\"PkgAuthors\">\1</div>" \
                         "cgalPkgDesc{1}=<div class=\"PkgDescription\">\1</div>" \
                         "cgalPkgManuals{2}=<div class=\"PkgManuals\"> <b>\ref \1 \"User Manual\"</b> <br> <b>\ref \2 \"Reference Manual\"</b> </div>" \
                         "cgalPkgSince{1}=<b>Introduced in:</b> \1<br>" \
                         "cgalPkgDependsOn{1}=<b>Depends on:</b> \1<br>" \
                         "cgalPkgLicense{1}=<b>License:</b> \1<br>" \
                         "cgalPkgBib{1}=<b>BibTeX:</b> \ref PSSkelSecHowToCite \"\1\"<br>" \
                         "cgalClassifedRefPages=\htmlonly[block] <h2 class=\"groupheader\">Classified Reference Pages</h2> \endhtmlonly" \
                         "cgalCRPSection{1}=<h2>\1</h2>" \
                         "cgalCRPSubsection{1}=<h3>\1</h3>" \
                         "cgalAutoToc=\tableofcontents" \
                         "cgalHeading{1}=<b>\1</b><br>" \
                         "cgalFootnote{1}=<span class=\"footnote\">\1</span>" \
                         "cgalNamedParamsBegin=<dl class=\"params\"><dt>Optional Named Parameters</dt><dd> <table class=\"params cgal_named_parameters\">" \
                         "cgalNamedParamsBegin{1}=<dl class=\"params\"><dt>\1</dt><dd> <table class=\"params cgal_named_parameters\">" \
                         "cgalNamedParamsEnd=</table> </dd> </dl>" \
                         "cgalParamNBegin{1}=<tr><td><b>\1</b><ul>" \
                         "cgalParamDescription{1}=<li>\1</li>" \
                         "cgalParamType{1}=<li><b>Type: </b>\1</li>" \
                         "cgalParamDefault{1}=<li><b>%Default: </b>\1</li>" \
                         "cgalParamExtra{1}=<li><b>Extra: </b>\1</li>" \
                         "cgalParamNEnd=</ul></td></tr>"
]==])
string(CONFIGURE "${PSS_DOC_DEFAULTS}" PSS_DOC_DEFAULTS)
file(WRITE "${CGAL_DOC_PACKAGE_DEFAULTS}" "${PSS_DOC_DEFAULTS}")

# Doxyfile.in uses ${...} only; its `@INCLUDE` line has a single `@` and is left alone.
configure_file("${PSS_DOC_DIR}/Doxyfile.in" "${PSS_DOC_BINARY_DIR}/Doxyfile")

# Runs Doxygen, prints its warnings and their number, and fails if there is any.
file(WRITE "${PSS_DOC_BINARY_DIR}/run_doxygen.cmake" [==[
file(REMOVE "${LOG}")
execute_process(COMMAND "${DOXYGEN}" "${DOXYFILE}" WORKING_DIRECTORY "${WORKDIR}" RESULT_VARIABLE rc)
set(count 0)
if(EXISTS "${LOG}")
  file(STRINGS "${LOG}" lines)
  foreach(line IN LISTS lines)
    if(line MATCHES "warning:|error:")
      math(EXPR count "${count} + 1")
    endif()
    message("${line}")
  endforeach()
endif()
message(STATUS "Doxygen warnings: ${count} (log: ${LOG})")
if(NOT rc EQUAL 0 OR count GREATER 0)
  # so that the next build runs Doxygen again instead of reusing this output
  file(REMOVE "${WORKDIR}/html/index.html")
  message(FATAL_ERROR "the documentation has Doxygen warnings (or Doxygen failed, exit code ${rc})")
endif()
message(STATUS "Documentation: ${WORKDIR}/html/index.html")
]==])

file(GLOB_RECURSE PSS_DOC_SOURCES CONFIGURE_DEPENDS
  "${PSS_DOC_DIR}/*.txt" "${PSS_DOC_DIR}/*.h" "${PSS_DOC_DIR}/fig/*.png"
  "${PSS_SOURCE_ROOT}/include/CGAL/*.h" "${PSS_SOURCE_ROOT}/include/CGAL/Point_set_skeletonization/*.h"
  "${PSS_SOURCE_ROOT}/include/CGAL/Point_set_skeletonization/IO/*.h"
  "${PSS_SOURCE_ROOT}/examples/Point_set_skeletonization/*.cpp")

add_custom_command(
  OUTPUT "${PSS_DOC_BINARY_DIR}/html/index.html"
  COMMAND "${CMAKE_COMMAND}" -DDOXYGEN=${DOXYGEN_EXECUTABLE} -DDOXYFILE=${PSS_DOC_BINARY_DIR}/Doxyfile
          -DLOG=${PSS_DOC_BINARY_DIR}/doxygen_warnings.log -DWORKDIR=${PSS_DOC_BINARY_DIR}
          -P "${PSS_DOC_BINARY_DIR}/run_doxygen.cmake"
  DEPENDS ${PSS_DOC_SOURCES} "${PSS_DOC_BINARY_DIR}/Doxyfile" "${CGAL_DOC_PACKAGE_DEFAULTS}"
  WORKING_DIRECTORY "${PSS_DOC_BINARY_DIR}"
  COMMENT "Generating the Point_set_skeletonization documentation with Doxygen"
  VERBATIM)
add_custom_target(doc DEPENDS "${PSS_DOC_BINARY_DIR}/html/index.html")
