#include "grasp/qhull_hull.hpp"

#include <algorithm>
#include <csetjmp>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <vector>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

namespace matgrasp::detail {
namespace {

// qhull reports errors by longjmp to qh->errexit. qh_new_qhull arms it itself; qh_getarea
// runs after it returned, so it gets its own jump target here. This function holds no C++
// objects with destructors, so jumping out of it skips nothing.
int area_volume(qhT* qh) {
  qh->NOerrexit = False;
  int code = setjmp(qh->errexit);
  if (code == 0) qh_getarea(qh, qh->facet_list);
  qh->NOerrexit = True;
  return code;
}

// Captures qhull's messages for the error text instead of spilling them on stderr.
struct ErrorStream {
  char* buffer = nullptr;
  size_t size = 0;
  FILE* file = nullptr;
  ErrorStream() { file = open_memstream(&buffer, &size); }
  ~ErrorStream() {
    if (file) std::fclose(file);
    std::free(buffer);
  }
  std::string text() {
    if (!file) return {};
    std::fflush(file);
    return std::string(buffer, size);
  }
};

}  // namespace

HullSummary qhull_summary(const double* coords, int count, int dim, const char* options) {
  HullSummary out;
  // qhull may rescale its input in place; it gets a copy.
  std::vector<coordT> points(coords, coords + static_cast<size_t>(count) * dim);
  std::string command = std::string("qhull ") + options;
  ErrorStream err;
  FILE* errfile = err.file ? err.file : stderr;

  qhT qh_state;
  qhT* qh = &qh_state;
  qh_zero(qh, errfile);
  int code = qh_new_qhull(qh, dim, count, points.data(), False, command.data(), nullptr, errfile);
  if (code == qh_ERRnone) code = area_volume(qh);

  if (code == qh_ERRnone) {
    double min_distance = std::numeric_limits<double>::infinity();
    int facets = 0;
    facetT* facet;
    FORALLfacets {
      if (facet->upperdelaunay && qh->DELAUNAY) continue;
      min_distance = std::min(min_distance, -facet->offset);
      ++facets;
    }
    out.status = HullStatus::Ok;
    out.min_distance = min_distance;
    out.volume = qh->totvol;
    out.facets = facets;
  } else {
    out.status = code == qh_ERRsingular ? HullStatus::Flat : HullStatus::Failed;
    out.message = "qhull exit code " + std::to_string(code) + ": " + err.text();
  }

  qh_freeqhull(qh, !qh_ALL);
  int curlong = 0, totlong = 0;
  qh_memfreeshort(qh, &curlong, &totlong);
  return out;
}

}  // namespace matgrasp::detail
