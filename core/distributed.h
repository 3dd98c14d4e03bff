// distributed.h: the one way the suite's processes work together (MPI ranks under mpirun,
// built with -DPAA_MPI=ON; without it, or outside mpirun, one process and every call below is
// a no-op or the identity, without MPI).
//
// Contract:
// - ProcessSession: made once by main() for the whole process (MPI initialised, finalised on
//   exit). PMPI_ names throughout (the standard profiling entry points): Debian's sequential
//   MUMPS, linked through Ipopt, exports fake MPI_Init / MPI_Comm_rank / MPI_Finalize that
//   would shadow OpenMPI's.
// - process_rank() / process_count(): this process's rank (0 without MPI) and the ranks of the
//   run (1 without MPI).
// - The collectives (every rank must call them, in the same order): the texts of every rank
//   on every rank, rank 0's text on every rank (a sum over the ranks: distributed_for's
//   local_sums, in the loop's own message).
// - on_root(f): f() on rank 0 only; an exception it throws is thrown on every rank (on the
//   others as std::runtime_error with its message), so that a refusal on rank 0 (a locked
//   folder, a job too large) stops every rank instead of leaving them waiting.
// - distributed_for(n, local_for, body, encode, decode): every rank computes its share of
//   [0, n) (index i on rank i mod size: neighbouring indices, often of similar cost, go to
//   different ranks) with `local_for` (the caller's threads: local_for(m, f) runs f(k) for k
//   in [0, m)), then one collective gives every rank every result: encode(i) on the rank that
//   computed i, decode(i, text) on every other rank. encode/decode must round-trip bit for bit
//   (then every rank holds the same results and takes the same next step). An exception of a
//   body on any rank is thrown on every rank after the collective (its own on that rank, a
//   std::runtime_error naming the rank elsewhere): no rank waits for one that failed. With one
//   process: local_for(n, body), nothing else (no copy, no encoding). Not reentrant, and called
//   from one thread of each rank (MPI is initialised for one thread): never inside a body.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace paa {

class ProcessSession {
 public:
  ProcessSession(int* argc, char*** argv);
  ~ProcessSession();
  ProcessSession(const ProcessSession&) = delete;
  ProcessSession& operator=(const ProcessSession&) = delete;
};

int process_rank();
int process_count();

// Every rank's text in rank order, on every rank.
std::vector<std::string> gather_texts_to_all(const std::string& mine);
// Rank 0's *text on every rank.
void broadcast_text(std::string* text);

void on_root(const std::function<void()>& f);

using LocalFor = std::function<void(long n, const std::function<void(long)>& body)>;
// `local_sums` (optional): values this rank adds up while it computes its share (read once its
// share is done), summed over the ranks in the same message; the sums are returned (empty
// without local_sums; one process: local_sums() itself).
std::vector<long> distributed_for(long n, const LocalFor& local_for,
                                  const std::function<void(long)>& body,
                                  const std::function<std::string(long)>& encode,
                                  const std::function<void(long, std::string_view)>& decode,
                                  const std::function<std::vector<long>()>& local_sums = nullptr);

}  // namespace paa
