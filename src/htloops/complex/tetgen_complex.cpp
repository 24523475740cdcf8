// Volume complex by constrained tetrahedralization (TetGen 1.5), isolated in a child process.
#include <fcntl.h>
#include <malloc.h>
#include <poll.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <random>
#include <thread>

#include <tetgen.h>

#include "htloops/core/box.hpp"
#include "htloops/core/errors.hpp"
#include "htloops/complex/volume_complex.hpp"
#include "htloops/util/timer.hpp"

namespace htloops {
namespace {

// What a child process sends back through its pipe.
struct TetgenResult {
  int status = 0;             // 0 ok; TetGen's error code (1 memory, 2 internal, 3 self-
                              // intersection, 4 small feature, 5 close facets); 100 other
  std::string failure;        // set by the parent when the child died or timed out
  std::vector<Point> points;
  std::vector<Tet> tets;
  std::vector<Tet> neighbors;
  std::vector<Triangle> faces;  // -d: the intersecting input faces
  std::int64_t prefaulted = 0;  // bytes of heap a second thread pre-faulted
  double seconds = 0;           // the child's time in TetGen
};

bool write_all(int fd, const void* data, size_t size) {
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t w = ::write(fd, p, size);
    if (w < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    p += w;
    size -= static_cast<size_t>(w);
  }
  return true;
}

// What a child sends first; when status is 0, the arrays it counts follow in this order,
// as TetGen lays them out: points (3 doubles), tets (4 ints), their neighbours (4 ints),
// faces (3 ints). With the counts up front the parent reads each array straight into its
// own vector (TetgenJob::advance): no growing buffer to copy and no second copy.
struct WireHeader {
  std::int32_t status = 100;
  std::int64_t prefaulted = 0;
  double seconds = 0;
  std::int64_t points = 0, tets = 0, neighbors = 0, faces = 0;
};
static_assert(sizeof(Point) == 3 * sizeof(REAL) && sizeof(Tet) == 4 * sizeof(int) &&
                  sizeof(Triangle) == 3 * sizeof(int),
              "the result vectors take TetGen's arrays as they are");

// A facet of the PLC: a triangle (last id -1) or one of the box's quadrilaterals.
using Facet = std::array<Index, 4>;

// First touch of fresh memory is a large part of a big TetGen run (on the 2-core VM,
// a fifth of its samples at 1M faces are the kernel zeroing pages: TetGen's pools
// reach about 2 KB per input triangle). The child therefore reserves its heap up front
// (malloc from brk only, never trimmed) and a second thread pre-faults it with
// MADV_POPULATE_WRITE, which maps pages without touching their contents, so it may race
// TetGen's own writes there: only where the faults are taken changes, never the result.
// Returns the thread (not joinable if nothing was reserved) and sets *reserved.
std::thread prefault_heap(size_t bytes, std::int64_t* reserved) {
  // At most a quarter of the machine's memory (the reserve is resident once faulted).
  const long pages = ::sysconf(_SC_PHYS_PAGES), page_size = ::sysconf(_SC_PAGESIZE);
  if (pages > 0 && page_size > 0)
    bytes = std::min(bytes, static_cast<size_t>(pages) / 4 * static_cast<size_t>(page_size));
  if (bytes < (size_t{64} << 20)) return {};
  ::mallopt(M_MMAP_MAX, 0);         // every block from the brk heap
  ::mallopt(M_TRIM_THRESHOLD, -1);  // and none of it given back
  void* block = std::malloc(bytes);
  if (block == nullptr) return {};
  const uintptr_t page = static_cast<uintptr_t>(page_size > 0 ? page_size : 4096);
  const uintptr_t first = (reinterpret_cast<uintptr_t>(block) + page - 1) & ~(page - 1);
  std::free(block);  // back to the top chunk: TetGen's pools are cut from it, in order
  const uintptr_t last = reinterpret_cast<uintptr_t>(::sbrk(0));
  if (last == static_cast<uintptr_t>(-1) || last <= first) return {};
  char* const begin = reinterpret_cast<char*>(first);
  char* const end = reinterpret_cast<char*>(last);
  *reserved = static_cast<std::int64_t>(last - first);
  return std::thread([begin, end] {
#ifdef MADV_POPULATE_WRITE
    constexpr size_t kStep = size_t{8} << 20;
    for (char* p = begin; p < end; p += kStep)
      if (::madvise(p, std::min<size_t>(kStep, static_cast<size_t>(end - p)), MADV_POPULATE_WRITE) != 0)
        break;
#endif
  });
}

// How a TetGen child runs. A run that has both cores to itself pre-faults its heap on a
// second thread; a run racing a preferred one (a later strategy) runs at the lowest
// priority, on what the preferred run and the parent's landmark thread leave; without
// `delaunay_recovery` TetGen's last step is left out (tetrahedralize_plc).
struct ChildRole {
  bool prefault = false;
  bool background = false;
  bool delaunay_recovery = true;
};

// TetGen 1.5's tetrahedralize() for a PLC with -Y and no refinement, quality, coarsening,
// added points or optimisation (the switches build_complex_tetgen uses): the same steps
// in the same order, except that without `delaunay_recovery` the last one,
// recoverdelaunay(), which flips the recovered tetrahedralization back to a constrained
// Delaunay one, is left out. K need only be a tetrahedralization in which the surface is a
// subcomplex (the paper's section 3), and at a million faces those flips are a quarter of
// TetGen's time (docs/design.md, "Where the time goes"). Other switches go to
// tetrahedralize() itself.
void tetrahedralize_plc(char* switches, tetgenio* in, tetgenio* out, bool delaunay_recovery) {
  tetgenbehavior b;
  if (!b.parse_commandline(switches)) throw 10;
  const bool steps_known = b.plc && b.nobisect && !b.refine && !b.quality && !b.coarsen &&
                           !b.metric && !b.insertaddpoints && !b.diagnose && b.optlevel == 0 &&
                           b.nojettison && b.nofacewritten && b.order == 1 && !b.convex &&
                           !b.nonodewritten && !b.noelewritten;
  if (delaunay_recovery || !steps_known) {
    tetrahedralize(&b, in, out);
    return;
  }
  tetgenmesh m;
  m.b = &b;
  m.in = in;
  m.addin = nullptr;
  m.initializepools();
  m.transfernodes();
  exactinit(b.verbose, b.noexact, b.nostaticfilter, m.xmax - m.xmin, m.ymax - m.ymin,
            m.zmax - m.zmin);
  clock_t clock_mark;
  m.incrementaldelaunay(clock_mark);
  m.meshsurface();
  m.recoverboundary(clock_mark);
  m.carveholes();
  if (m.subvertstack->objects > 0l) m.suppresssteinerpoints();
  out->firstnumber = in->firstnumber;
  out->mesh_dim = in->mesh_dim;
  m.outnodes(out);
  if (m.tetrahedrons->items > 0l) m.outelements(out);
  if (b.neighout) m.outneighbors(out);
}

// Runs in the child: tetrahedralize and stream the result to fd. Never returns.
[[noreturn]] void child_run(int fd, const std::vector<Point>& points,
                            const std::vector<Facet>& triangles, const std::string& flags,
                            ChildRole role) {
  if (role.background) ::setpriority(PRIO_PROCESS, 0, 19);
  // The library prints nothing on stdout: TetGen's chatter goes to /dev/null.
  const int devnull = ::open("/dev/null", O_WRONLY);
  if (devnull >= 0) {
    ::dup2(devnull, STDOUT_FILENO);
    ::dup2(devnull, STDERR_FILENO);
  }
  int status = 0;
  std::int64_t prefaulted = 0;
  double seconds = 0;
  std::thread prefault = role.prefault
                             ? prefault_heap(size_t{2048} * triangles.size(), &prefaulted)
                             : std::thread();
  tetgenio in, out;
  try {
    in.firstnumber = 0;
    in.numberofpoints = static_cast<int>(points.size());
    in.pointlist = new REAL[3 * points.size()];
    for (size_t i = 0; i < points.size(); ++i)
      for (int k = 0; k < 3; ++k) in.pointlist[3 * i + k] = points[i][k];
    const size_t nf = triangles.size();
    in.numberoffacets = static_cast<int>(nf);
    in.facetlist = new tetgenio::facet[nf];
    for (size_t i = 0; i < nf; ++i) {
      tetgenio::facet& f = in.facetlist[i];
      tetgenio::init(&f);
      f.numberofpolygons = 1;
      f.polygonlist = new tetgenio::polygon[1];
      tetgenio::init(&f.polygonlist[0]);
      const int corners = triangles[i][3] < 0 ? 3 : 4;
      f.polygonlist[0].numberofvertices = corners;
      f.polygonlist[0].vertexlist = new int[corners];
      for (int k = 0; k < corners; ++k) f.polygonlist[0].vertexlist[k] = triangles[i][k];
    }
    std::string sw = flags;
    const auto t0 = Clock::now();
    tetrahedralize_plc(sw.data(), &in, &out, role.delaunay_recovery);
    seconds = seconds_since(t0);
  } catch (int code) {
    status = code == 0 ? 100 : code;
  } catch (...) {
    status = 100;
  }
  if (prefault.joinable()) prefault.join();
  WireHeader h;
  h.status = status;
  h.prefaulted = prefaulted;
  h.seconds = seconds;
  if (status == 0) {
    h.points = out.pointlist ? out.numberofpoints : 0;
    h.tets = out.tetrahedronlist ? out.numberoftetrahedra : 0;
    h.neighbors = out.neighborlist ? out.numberoftetrahedra : 0;
    h.faces = out.trifacelist ? out.numberoftrifaces : 0;
  }
  if (write_all(fd, &h, sizeof h) && status == 0 &&
      write_all(fd, out.pointlist, static_cast<size_t>(h.points) * sizeof(Point)) &&
      write_all(fd, out.tetrahedronlist, static_cast<size_t>(h.tets) * sizeof(Tet)) &&
      write_all(fd, out.neighborlist, static_cast<size_t>(h.neighbors) * sizeof(Tet))) {
    write_all(fd, out.trifacelist, static_cast<size_t>(h.faces) * sizeof(Triangle));
  }
  ::close(fd);
  ::_exit(0);
}

// A TetGen run in a forked child, whose result streams back through a pipe.
class TetgenJob {
 public:
  TetgenJob(const std::vector<Point>& points, const std::vector<Facet>& facets,
            const std::string& flags, double timeout_seconds, ChildRole role)
      : timeout_(timeout_seconds), start_(Clock::now()) {
    int fds[2];
    if (::pipe(fds) != 0) {
      fail(std::string("cannot create a pipe: ") + std::strerror(errno));
      return;
    }
    pid_ = ::fork();
    if (pid_ < 0) {
      ::close(fds[0]);
      ::close(fds[1]);
      fail(std::string("cannot fork: ") + std::strerror(errno));
      return;
    }
    if (pid_ == 0) {
      ::close(fds[0]);
      child_run(fds[1], points, facets, flags, role);
    }
    ::close(fds[1]);
    fd_ = fds[0];
#ifdef F_SETPIPE_SZ
    ::fcntl(fd_, F_SETPIPE_SZ, 1 << 20);  // fewer wake-ups for a result of gigabytes
#endif
  }
  ~TetgenJob() { cancel(); }
  TetgenJob(const TetgenJob&) = delete;
  TetgenJob& operator=(const TetgenJob&) = delete;

  bool done() const { return done_; }
  int fd() const { return fd_; }
  // Milliseconds until this job's deadline (-1: none, for an infinite timeout), 0 when it
  // has passed.
  int wait_ms() const {
    if (!std::isfinite(timeout_)) return -1;
    const double left = timeout_ - seconds_since(start_);
    return left <= 0 ? 0 : static_cast<int>(std::min(left * 1000.0, 1e9)) + 1;
  }
  // Reads what is available (after poll said so), or ends the job at its deadline.
  void advance() {
    if (done_) return;
    if (wait_ms() == 0) {
      ::kill(pid_, SIGKILL);
      reap();
      char limit[32];
      std::snprintf(limit, sizeof limit, "%g", timeout_);
      fail(std::string("timed out after ") + limit + " s");
      return;
    }
    // The header, then each array straight into its vector; past them only the end of
    // the stream (or garbage, which makes the result truncated) can come.
    char* dst = scratch_;
    size_t want = sizeof scratch_;
    if (header_got_ < sizeof header_) {
      dst = reinterpret_cast<char*>(&header_) + header_got_;
      want = sizeof header_ - header_got_;
    } else if (target_ < targets_.size()) {
      dst = targets_[target_].first + target_got_;
      want = std::min(targets_[target_].second - target_got_, size_t{8} << 20);
    }
    const ssize_t n = ::read(fd_, dst, want);
    if (n < 0 && errno == EINTR) return;
    if (n <= 0) {
      finish();
      return;
    }
    const size_t got = static_cast<size_t>(n);
    if (header_got_ < sizeof header_) {
      header_got_ += got;
      if (header_got_ == sizeof header_) take_header();
    } else if (target_ < targets_.size()) {
      target_got_ += got;
      while (target_ < targets_.size() && target_got_ == targets_[target_].second) {
        ++target_;
        target_got_ = 0;
      }
    } else {
      extra_ = true;
    }
  }
  // Stops a job whose result is no longer wanted.
  void cancel() {
    if (done_ || pid_ <= 0) return;
    ::kill(pid_, SIGKILL);
    reap();
    fail("cancelled");
  }
  TetgenResult take() { return std::move(result_); }

 private:
  void fail(const std::string& why) {
    result_.status = 100;
    result_.failure = why;
    done_ = true;
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }
  int reap() {
    int wstatus = 0;
    while (::waitpid(pid_, &wstatus, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
    return wstatus;
  }
  void finish() {
    const int wstatus = reap();
    if (WIFSIGNALED(wstatus)) {
      const int sig = WTERMSIG(wstatus);
      fail(std::string("tetgen was killed by signal ") + std::to_string(sig) + " (" +
           (sig == SIGABRT ? "internal assertion" : strsignal(sig)) + ")");
      return;
    }
    TetgenResult& result = result_;
    done_ = true;
    ::close(fd_);
    fd_ = -1;
    if (header_got_ < sizeof header_) {
      result.status = 100;
      result.failure = "tetgen exited without a result";
      return;
    }
    result.status = header_.status;
    result.prefaulted = header_.prefaulted;
    result.seconds = header_.seconds;
    if (result.status != 0) {
      static const char* const reasons[] = {"",
                                            "out of memory",
                                            "internal error",
                                            "self-intersection",
                                            "very small input feature",
                                            "two very close input facets"};
      result.failure = "tetgen error " + std::to_string(result.status) +
                       (result.status >= 1 && result.status <= 5
                            ? std::string(" (") + reasons[result.status] + ")"
                            : std::string());
      return;
    }
    if (!counts_ok() || target_ < targets_.size() || extra_) {
      result = TetgenResult{};
      result.status = 100;
      result.failure = "truncated tetgen result";
    }
  }
  // Whether the header's counts can be a result (ids fit an Index; neighbours, if any,
  // one row per tet).
  bool counts_ok() const {
    constexpr std::int64_t kMax = std::numeric_limits<Index>::max();
    auto fits = [&](std::int64_t n) { return n >= 0 && n <= kMax; };
    return fits(header_.points) && fits(header_.tets) && fits(header_.faces) &&
           (header_.neighbors == 0 || header_.neighbors == header_.tets);
  }
  // The header is in: size the result's vectors and aim the reads at them.
  void take_header() {
    if (header_.status != 0 || !counts_ok()) return;
    result_.points.resize(static_cast<size_t>(header_.points));
    result_.tets.resize(static_cast<size_t>(header_.tets));
    result_.neighbors.resize(static_cast<size_t>(header_.neighbors));
    result_.faces.resize(static_cast<size_t>(header_.faces));
    auto aim = [&](auto& v) {
      if (!v.empty()) targets_.push_back({reinterpret_cast<char*>(v.data()), v.size() * sizeof(v[0])});
    };
    aim(result_.points);
    aim(result_.tets);
    aim(result_.neighbors);
    aim(result_.faces);
  }

  double timeout_;
  Clock::time_point start_;
  pid_t pid_ = -1;
  int fd_ = -1;
  bool done_ = false;
  WireHeader header_;
  size_t header_got_ = 0;
  std::vector<std::pair<char*, size_t>> targets_;  // the result's arrays, in wire order
  size_t target_ = 0, target_got_ = 0;
  bool extra_ = false;  // bytes after the last array
  char scratch_[64];
  TetgenResult result_;
};

// Waits until every job in `jobs` that is not done has made progress or ended.
void wait_for_any(const std::vector<TetgenJob*>& jobs) {
  std::vector<pollfd> fds;
  std::vector<TetgenJob*> live;
  int wait_ms = -1;
  for (TetgenJob* j : jobs)
    if (!j->done()) {
      fds.push_back({j->fd(), POLLIN, 0});
      live.push_back(j);
      const int w = j->wait_ms();
      if (w >= 0) wait_ms = wait_ms < 0 ? w : std::min(wait_ms, w);
    }
  if (live.empty()) return;
  const int ready = ::poll(fds.data(), fds.size(), wait_ms);
  if (ready < 0) return;  // EINTR: the caller loops
  for (size_t i = 0; i < live.size(); ++i)
    if (fds[i].revents != 0 || live[i]->wait_ms() == 0) live[i]->advance();
}

TetgenResult run_tetgen_isolated(const std::vector<Point>& points,
                                 const std::vector<Facet>& facets, const std::string& flags,
                                 double timeout_seconds) {
  TetgenJob job(points, facets, flags, timeout_seconds, ChildRole{});
  while (!job.done()) wait_for_any({&job});
  return job.take();
}

std::vector<Facet> to_facets(const std::vector<Triangle>& triangles) {
  std::vector<Facet> facets;
  facets.reserve(triangles.size() + 6);
  for (const Triangle& t : triangles) facets.push_back({t[0], t[1], t[2], -1});
  return facets;
}

// Points of the PLC: the surface vertices, then the 8 corners of the padded box; facets:
// the surface triangles, then the 6 box faces (as quadrilaterals, so that TetGen is free
// to triangulate them).
void add_box(std::vector<Point>& points, std::vector<Facet>& facets, double padding) {
  const Index b = static_cast<Index>(points.size());
  const std::array<Point, 8> corners = padded_box_corners(points, padding);
  points.insert(points.end(), corners.begin(), corners.end());
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) facets.push_back({b + q[0], b + q[1], b + q[2], b + q[3]});
}

}  // namespace

std::array<Point, 8> padded_box_corners(const std::vector<Point>& points, double padding) {
  const Box box = bounding_box(points);
  Point lo = box.lo, hi = box.hi;
  const double size = box.largest_side();
  double magnitude = 0;
  for (const Point& p : points)
    for (int k = 0; k < 3; ++k) magnitude = std::max(magnitude, std::abs(p[k]));
  const double pad = padding * size + 1e-3 * (1.0 + magnitude);
  for (int k = 0; k < 3; ++k) {
    lo[k] -= pad;
    hi[k] += pad;
  }
  std::array<Point, 8> corners;
  for (int i = 0; i < 8; ++i)
    corners[i] = {(i & 1) ? hi[0] : lo[0], (i & 2) ? hi[1] : lo[1], (i & 4) ? hi[2] : lo[2]};
  return corners;
}

VolumeComplex build_complex_tetgen(const std::vector<Point>& points,
                                  const std::vector<Triangle>& triangles,
                                  const std::string& name, const ComplexOptions& options,
                                  const std::vector<Index>* vertex_ids) {
  const Index n = static_cast<Index>(points.size());
  std::vector<Point> plc_points = points;
  std::vector<Facet> plc_triangles = to_facets(triangles);
  add_box(plc_points, plc_triangles, options.box_padding);

  // -p: the PLC; -Y: no Steiner points on the surface; -M: keep coplanar facets apart;
  // -O0: no optimisation; -z: 0-based; -J: keep the input points in order; -n: neighbours;
  // -F: no face or edge lists; -Q: quiet. -Y1/3 (Steiner point suppression level 3 instead
  // of 2) goes first: it was as fast or faster than plain -Y on every shared mesh where both
  // work (skull 4.1 s vs 5.0 s, turbine, casting, rocker arm equal) and it recovers the
  // triangles plain -Y loses or aborts on (Teapot_subdiv2, cheese_subdiv2), so large inputs,
  // which cannot race strategies, do not pay for a failed first run.
  struct Attempt {
    const char* flags;
    bool perturb;
  };
  // In order of preference (exact input first; the perturbed copy is the last resort).
  std::vector<Attempt> attempts = {
      {"pY1/3MQFO0zJn", false}, {"pYMQFO0zJn", false}, {"pY1/2/2MQFO0zJn", false}};
  if (options.allow_perturbation) attempts.push_back({"pYMQFO0zJn", true});

  double shortest = std::numeric_limits<double>::infinity();
  for (const Triangle& t : triangles)
    for (int k = 0; k < 3; ++k) {
      const Point& a = points[t[k]];
      const Point& b = points[t[(k + 1) % 3]];
      shortest = std::min(shortest, std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]));
    }
  auto input_of = [&](const Attempt& attempt) {
    std::vector<Point> input = plc_points;
    if (attempt.perturb) {
      std::mt19937_64 rng(12345);
      std::uniform_real_distribution<double> jitter(-1e-6 * shortest, 1e-6 * shortest);
      for (Index i = 0; i < n; ++i)
        for (int k = 0; k < 3; ++k) input[i][k] += jitter(rng);
    }
    return input;
  };
  const bool delaunay_recovery = triangles.size() <= options.delaunay_recovery_max_triangles;
  const double timeout = options.tetgen_timeout_seconds.value_or(default_tetgen_timeout(triangles.size()));
  auto label_of = [&](const Attempt& attempt) {
    return std::string("tetgen -") + attempt.flags + (attempt.perturb ? " on a perturbed copy" : "") +
           (delaunay_recovery ? "" : ", without Delaunay recovery");
  };

  VolumeComplex complex;
  bool saw_self_intersection = false;
  // Checks a finished run; on success fills `complex` and returns true.
  auto accept = [&](const Attempt& attempt, TetgenResult r) {
    ++complex.attempts;
    const std::string label = label_of(attempt);
    if (r.status != 0) {
      if (r.status == 3) saw_self_intersection = true;
      complex.notes.push_back(label + ": " + r.failure);
      return false;
    }
    // -J keeps the input points first and in order: check it rather than trust it.
    const std::vector<Point> input = input_of(attempt);
    bool order_kept = r.points.size() >= input.size();
    for (size_t i = 0; order_kept && i < input.size(); ++i) order_kept = r.points[i] == input[i];
    if (!order_kept) {
      complex.notes.push_back(label + ": output does not keep the input points in order");
      return false;
    }
    for (Index i = 0; i < n; ++i) r.points[i] = points[i];  // undo any perturbation
    complex.points = std::move(r.points);
    complex.num_surface_vertices = n;
    complex.tets = std::move(r.tets);
    complex.neighbors = std::move(r.neighbors);
    try {
      label_sides(complex, triangles, name);
    } catch (const Error& e) {
      if (e.kind() != ErrorKind::VolumeFailed) throw;
      complex.notes.push_back(label + ": " + e.what());
      return false;
    }
    complex.method = label;
    complex.prefaulted_bytes = r.prefaulted;
    complex.tetgen_seconds = r.seconds;
    return true;
  };

  // Runs `window` attempts at a time (each in its own process), and takes the first in
  // order of preference that succeeds: the answer does not depend on the window.
  const bool race = options.parallel_runs > 1 && triangles.size() <= options.parallel_max_triangles;
  const size_t window = race ? static_cast<size_t>(options.parallel_runs) : 1;
  for (size_t first = 0; first < attempts.size(); first += window) {
    const size_t last = std::min(attempts.size(), first + window);
    std::vector<std::unique_ptr<TetgenJob>> jobs;
    for (size_t i = first; i < last; ++i)
      jobs.push_back(std::make_unique<TetgenJob>(input_of(attempts[i]), plc_triangles,
                                                 attempts[i].flags,
                                                 timeout,
                                                 ChildRole{options.prefault_thread && last - first == 1,
                                                           i > first, delaunay_recovery}));
    std::vector<TetgenJob*> pending;
    for (auto& j : jobs) pending.push_back(j.get());
    for (size_t i = first; i < last; ++i) {
      TetgenJob& job = *jobs[i - first];
      while (!job.done()) wait_for_any(pending);
      if (accept(attempts[i], job.take())) return complex;  // later jobs are cancelled
    }
  }

  std::string history;
  for (const std::string& note : complex.notes) history += "; " + note;
  // Every strategy failed: is the surface self-intersecting? (-d lists the input faces that
  // intersect; TetGen often crashes on such input rather than saying so.)
  // (On the surface alone: with the box around it TetGen 1.5 -d can abort.)
  TetgenResult d = run_tetgen_isolated(points, to_facets(triangles), "pdQz",
                                       timeout);
  if ((d.status == 0 && !d.faces.empty()) || (d.status != 0 && saw_self_intersection)) {
    std::string detail;
    if (!d.faces.empty()) {
      auto id = [&](Index v) { return std::to_string(v < n && vertex_ids ? (*vertex_ids)[v] : v); };
      detail = ": " + std::to_string(d.faces.size()) +
               " triangle(s) intersect others, first the one at vertices " + id(d.faces[0][0]) +
               " " + id(d.faces[0][1]) + " " + id(d.faces[0][2]);
    }
    throw Error(ErrorKind::SelfIntersection, name + ": surface intersects itself" + detail);
  }
  if (d.status != 0) history += "; self-intersection check (tetgen -d): " + d.failure;
  throw Error(ErrorKind::VolumeFailed, name + ": no volume complex could be built" + history);
}

}  // namespace htloops
