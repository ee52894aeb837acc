#include "reference/ident/detail/sdp_solver.hpp"

#include <cstdlib>
#include <map>
#include <mutex>
#include <new>
#include <stdexcept>
#include <tuple>
#include <utility>

// CSDP is C. Its headers declare the int-indexed structures of CSDP 6.x (no unsigned short
// indices, so no NOSHORTS is needed; BIT64 only changes the index macros, which are not used).
extern "C" {
#include <csdp/declarations.h>
}

namespace {

// CSDP calls user_exit() once per interior-point iteration; its library default returns 0
// ("continue"). This definition interposes on it (libsdp.so calls it through the PLT) and counts
// the iterations of the current solve, per thread.
thread_local int csdp_iterations = 0;

}  // namespace

extern "C" int user_exit(int /*n*/,
                         int /*k*/,
                         struct blockmatrix /*C*/,
                         double* /*a*/,
                         double /*dobj*/,
                         double /*pobj*/,
                         double /*constant_offset*/,
                         struct constraintmatrix* /*constraints*/,
                         struct blockmatrix /*X*/,
                         double* /*y*/,
                         struct blockmatrix /*Z*/,
                         struct paramstruc /*params*/) {
  ++csdp_iterations;
  return 0;
}

namespace locoid::detail {
namespace {

template <class T>
T* c_alloc(std::size_t count) {
  void* p = std::calloc(count == 0 ? 1 : count, sizeof(T));
  if (p == nullptr) throw std::bad_alloc();
  return static_cast<T*>(p);
}

// CSDP's defaults (initparams() without a param.csdp file).
paramstruc default_params() {
  paramstruc p{};
  p.axtol = 1e-8;
  p.atytol = 1e-8;
  p.objtol = 1e-8;
  p.pinftol = 1e8;
  p.dinftol = 1e8;
  p.maxiter = 100;
  p.minstepfrac = 0.90;
  p.maxstepfrac = 0.97;
  p.minstepp = 1e-8;
  p.minstepd = 1e-8;
  p.usexzgap = 1;
  p.tweakgap = 0;
  p.affine = 0;
  p.perturbobj = 1;
  p.fastmode = 0;
  return p;
}

using Key = std::tuple<int, int, int>;  // block, row, col (row <= col), all 0-based

std::map<Key, double> merged(const std::vector<SdpEntry>& entries) {
  std::map<Key, double> out;
  for (const SdpEntry& e : entries)
    out[{e.block, std::min(e.row, e.col), std::max(e.row, e.col)}] += e.value;
  return out;
}

void check_entries(const SdpProblem& problem, const std::vector<SdpEntry>& entries) {
  for (const SdpEntry& e : entries) {
    if (e.block < 0 || e.block >= static_cast<int>(problem.blocks.size()))
      throw std::invalid_argument("solve_sdp: entry in block " + std::to_string(e.block) +
                                  ", expected a block in [0, " +
                                  std::to_string(problem.blocks.size()) + ")");
    const SdpBlock& b = problem.blocks[static_cast<std::size_t>(e.block)];
    if (e.row < 0 || e.col < 0 || e.row >= b.size || e.col >= b.size)
      throw std::invalid_argument("solve_sdp: entry (" + std::to_string(e.row) + ", " +
                                  std::to_string(e.col) + ") outside block " +
                                  std::to_string(e.block) + " of size " + std::to_string(b.size));
  }
}

// Builds CSDP's C (= F_0) in freshly malloc'ed storage (free_prob releases it).
blockmatrix make_constant(const SdpProblem& problem) {
  blockmatrix C{};
  C.nblocks = static_cast<int>(problem.blocks.size());
  C.blocks = c_alloc<blockrec>(problem.blocks.size() + 1);
  for (std::size_t b = 0; b < problem.blocks.size(); ++b) {
    blockrec& r = C.blocks[b + 1];
    const int size = problem.blocks[b].size;
    r.blocksize = size;
    r.blockcategory = MATRIX;
    r.data.mat = c_alloc<double>(static_cast<std::size_t>(size) * size);
  }
  for (const auto& [key, value] : merged(problem.constant)) {
    const auto [block, row, col] = key;
    blockrec& r = C.blocks[block + 1];
    r.data.mat[static_cast<std::size_t>(col) * r.blocksize + row] = value;
    r.data.mat[static_cast<std::size_t>(row) * r.blocksize + col] = value;
  }
  return C;
}

// One linked list of sparse blocks per constraint (variable), 1-based as CSDP expects.
constraintmatrix* make_constraints(const SdpProblem& problem) {
  const std::size_t k = problem.coeffs.size();
  constraintmatrix* constraints = c_alloc<constraintmatrix>(k + 1);
  for (std::size_t i = 0; i < k; ++i) {
    std::map<int, std::vector<std::pair<Key, double>>> by_block;
    for (const auto& [key, value] : merged(problem.coeffs[i]))
      if (value != 0) by_block[std::get<0>(key)].push_back({key, value});
    // Prepending in decreasing block order leaves the list in increasing block order.
    for (auto it = by_block.rbegin(); it != by_block.rend(); ++it) {
      const std::size_t count = it->second.size();
      sparseblock* sb = c_alloc<sparseblock>(1);
      sb->blocknum = it->first + 1;
      sb->blocksize = problem.blocks[static_cast<std::size_t>(it->first)].size;
      sb->constraintnum = static_cast<int>(i + 1);
      sb->numentries = static_cast<int>(count);
      sb->entries = c_alloc<double>(count + 1);
      sb->iindices = c_alloc<int>(count + 1);
      sb->jindices = c_alloc<int>(count + 1);
      for (std::size_t e = 0; e < count; ++e) {
        const auto& [key, value] = it->second[e];
        sb->iindices[e + 1] = std::get<1>(key) + 1;
        sb->jindices[e + 1] = std::get<2>(key) + 1;
        sb->entries[e + 1] = value;
      }
      sb->next = constraints[i + 1].blocks;
      sb->nextbyblock = nullptr;
      constraints[i + 1].blocks = sb;
    }
  }
  return constraints;
}

// The set-up easy_sdp() does before sdp() (sparsity flags, cross links, byblocks, fill), then
// sdp() itself with printlevel 0 and the default parameters.
int run_sdp(int n,
            int k,
            blockmatrix C,
            double* a,
            constraintmatrix* constraints,
            blockmatrix X,
            double* y,
            blockmatrix Z,
            double* pobj,
            double* dobj) {
  const paramstruc params = default_params();
  blockmatrix work1, work2, work3, bestx, bestz, Zi, dZ, dX, cholxinv, cholzinv;
  alloc_mat(C, &work1);
  alloc_mat(C, &work2);
  alloc_mat(C, &work3);
  alloc_mat_packed(C, &bestx);
  alloc_mat_packed(C, &bestz);
  alloc_mat_packed(C, &cholxinv);
  alloc_mat_packed(C, &cholzinv);
  alloc_mat(C, &Zi);
  alloc_mat(C, &dZ);
  alloc_mat(C, &dX);
  const std::size_t vec = static_cast<std::size_t>(std::max(n, k)) + 1;
  std::vector<double*> workvec(9);
  for (double*& w : workvec) w = c_alloc<double>(vec);  // workvec1..8 and diagO
  double* besty = c_alloc<double>(static_cast<std::size_t>(k) + 1);
  double* rhs = c_alloc<double>(static_cast<std::size_t>(k) + 1);
  double* dy = c_alloc<double>(static_cast<std::size_t>(k) + 1);
  double* dy1 = c_alloc<double>(static_cast<std::size_t>(k) + 1);
  double* Fp = c_alloc<double>(static_cast<std::size_t>(k) + 1);
  const int ldam = (k % 2 == 0) ? k + 1 : k;
  double* O = c_alloc<double>(static_cast<std::size_t>(ldam) * ldam);

  for (int i = 1; i <= k; ++i)
    for (sparseblock* p = constraints[i].blocks; p != nullptr; p = p->next) {
      const double nnz = p->numentries, size = p->blocksize;
      p->issparse =
          (1.0 * k * k * nnz * nnz > 0.125 * k * size * size * size && p->numentries > 5) ? 0 : 1;
      p->nextbyblock = nullptr;
    }
  for (int i = 1; i <= k; ++i)
    for (sparseblock* p = constraints[i].blocks; p != nullptr; p = p->next) {
      if (p->nextbyblock != nullptr) continue;
      sparseblock* prev = nullptr;
      for (int j = i + 1; j <= k; ++j)
        for (sparseblock* q = constraints[j].blocks; q != nullptr; q = q->next)
          if (q->blocknum == p->blocknum) {
            (prev == nullptr ? p : prev)->nextbyblock = q;
            q->nextbyblock = nullptr;
            prev = q;
            break;
          }
    }
  sparseblock** byblocks = c_alloc<sparseblock*>(static_cast<std::size_t>(C.nblocks) + 1);
  for (int i = 1; i <= k; ++i)
    for (sparseblock* p = constraints[i].blocks; p != nullptr; p = p->next)
      if (byblocks[p->blocknum] == nullptr) byblocks[p->blocknum] = p;
  constraintmatrix fill{};
  makefill(k, C, constraints, &fill, work1, 0);
  sort_entries(k, C, constraints);

  const int code = sdp(n,
                       k,
                       C,
                       a,
                       0.0,
                       constraints,
                       byblocks,
                       fill,
                       X,
                       y,
                       Z,
                       cholxinv,
                       cholzinv,
                       pobj,
                       dobj,
                       work1,
                       work2,
                       work3,
                       workvec[0],
                       workvec[1],
                       workvec[2],
                       workvec[3],
                       workvec[4],
                       workvec[5],
                       workvec[6],
                       workvec[7],
                       workvec[8],
                       bestx,
                       besty,
                       bestz,
                       Zi,
                       O,
                       rhs,
                       dZ,
                       dX,
                       dy,
                       dy1,
                       Fp,
                       0,
                       params);

  free_mat(work1);
  free_mat(work2);
  free_mat(work3);
  free_mat_packed(bestx);
  free_mat_packed(bestz);
  free_mat_packed(cholxinv);
  free_mat_packed(cholzinv);
  free_mat(Zi);
  free_mat(dZ);
  free_mat(dX);
  for (double* w : workvec) std::free(w);
  std::free(besty);
  std::free(rhs);
  std::free(dy);
  std::free(dy1);
  std::free(Fp);
  std::free(O);
  std::free(byblocks);
  for (sparseblock* p = fill.blocks; p != nullptr;) {
    std::free(p->entries);
    std::free(p->iindices);
    std::free(p->jindices);
    sparseblock* next = p->next;
    std::free(p);
    p = next;
  }
  return code;
}

}  // namespace

void SdpProblem::add(int variable, int block, int row, int col, double value) {
  coeffs.at(static_cast<std::size_t>(variable)).push_back({block, row, col, value});
}

void SdpProblem::add_constant(int block, int row, int col, double value) {
  constant.push_back({block, row, col, value});
}

SdpSolution solve_sdp(const SdpProblem& problem) {
  const int k = static_cast<int>(problem.coeffs.size());
  if (k == 0 || problem.blocks.empty())
    throw std::invalid_argument("solve_sdp: expected at least one variable and one block, got " +
                                std::to_string(k) + " and " +
                                std::to_string(problem.blocks.size()));
  if (problem.cost.size() != k)
    throw std::invalid_argument("solve_sdp: expected " + std::to_string(k) + " cost entries, got " +
                                std::to_string(problem.cost.size()));
  check_entries(problem, problem.constant);
  int n = 0;
  for (const SdpBlock& b : problem.blocks) {
    if (b.size < 1)
      throw std::invalid_argument("solve_sdp: expected block sizes >= 1, got " +
                                  std::to_string(b.size));
    n += b.size;
  }
  for (std::size_t i = 0; i < problem.coeffs.size(); ++i) {
    check_entries(problem, problem.coeffs[i]);
    bool any = false;
    for (const auto& entry : merged(problem.coeffs[i])) any = any || entry.second != 0;
    if (!any)
      throw std::invalid_argument("solve_sdp: variable " + std::to_string(i) +
                                  " appears in no block (hint: drop it or constrain it)");
  }

  // Debian's libsdp is not safe to call from two threads at once (two simultaneous solves crash
  // in its op_o: `locoid learn`'s sub-models identified on thread ranks, learn_ranks_test.cpp),
  // so solves are one at a time in a process.
  static std::mutex csdp_mutex;
  const std::lock_guard<std::mutex> lock(csdp_mutex);
  blockmatrix C = make_constant(problem);
  double* a = c_alloc<double>(static_cast<std::size_t>(k) + 1);
  for (int i = 0; i < k; ++i) a[i + 1] = problem.cost(i);
  constraintmatrix* constraints = make_constraints(problem);
  blockmatrix X{}, Z{};
  double* y = nullptr;
  initsoln(n, k, C, a, constraints, &X, &y, &Z);

  SdpSolution out;
  csdp_iterations = 0;
  out.code = run_sdp(n, k, C, a, constraints, X, y, Z, &out.primal_objective, &out.dual_objective);
  out.iterations = csdp_iterations;
  out.y.resize(k);
  for (int i = 0; i < k; ++i) out.y(i) = y[i + 1];
  free_prob(n, k, C, a, constraints, X, y, Z);
  return out;
}

std::string csdp_status(int code) {
  switch (code) {
    case 0:
      return "solved";
    case 1:
      return "primal infeasible";
    case 2:
      return "dual infeasible";
    case 3:
      return "solved with reduced accuracy";
    case 4:
      return "maximum iterations reached";
    case 5:
      return "stuck at the edge of primal feasibility";
    case 6:
      return "stuck at the edge of dual feasibility";
    case 7:
      return "lack of progress";
    case 8:
      return "X, Z or O singular";
    case 9:
      return "NaN or Inf detected";
    case 10:
      return "stopped by user_exit";
  }
  return "unknown return code " + std::to_string(code);
}

}  // namespace locoid::detail
