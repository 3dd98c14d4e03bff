// distributed.cpp: the processes of a run and their collectives (distributed.h).
#include "core/distributed.h"

#include <algorithm>
#include <cstring>
#include <exception>
#include <stdexcept>

#include "core/check.h"

#ifdef PAA_WITH_MPI
// PMPI_ names only (distributed.h: Debian's MUMPS shadows the MPI_ ones).
#include <mpi.h>
#endif

namespace paa {

namespace {

#ifdef PAA_WITH_MPI
bool mpi_running() {
  int init = 0, finalized = 0;
  PMPI_Initialized(&init);
  PMPI_Finalized(&finalized);
  return init && !finalized;
}

int as_count(size_t n) {
  PAA_CHECK(n < static_cast<size_t>(1) << 31, "an MPI message of 2 GiB or more");
  return static_cast<int>(n);
}

// Every rank's text on every rank in one collective where it fits: each rank sends a block of
// kBlock bytes (its length, then its text's first bytes); only when a text is longer does a
// second collective (Allgatherv) carry the rest. Assumption: the loops' messages are a few
// kB (a speed's record is ~600 bytes) and a collective's cost under load is its latency (one
// round instead of two).
constexpr size_t kBlock = 32768;
constexpr size_t kHead = sizeof(long);

std::vector<std::string> gather_to_all(const std::string& mine) {
  const int size = process_count();
  std::string block(kBlock, '\0');
  const long length = static_cast<long>(mine.size());
  std::memcpy(block.data(), &length, kHead);
  const size_t first = std::min(mine.size(), kBlock - kHead);
  std::memcpy(block.data() + kHead, mine.data(), first);
  std::string blocks(kBlock * size, '\0');
  PMPI_Allgather(block.data(), as_count(kBlock), MPI_CHAR, blocks.data(), as_count(kBlock),
                 MPI_CHAR, MPI_COMM_WORLD);
  std::vector<std::string> out(size);
  std::vector<int> rest(size, 0), offsets(size, 0);
  size_t total = 0;
  for (int r = 0; r < size; ++r) {
    long n = 0;
    std::memcpy(&n, blocks.data() + kBlock * r, kHead);
    const size_t held = std::min(static_cast<size_t>(n), kBlock - kHead);
    out[r].assign(blocks.data() + kBlock * r + kHead, held);
    rest[r] = as_count(static_cast<size_t>(n) - held);
    offsets[r] = as_count(total);
    total += static_cast<size_t>(rest[r]);
  }
  if (total == 0) return out;
  std::string all(total, '\0');
  PMPI_Allgatherv(mine.data() + first, as_count(mine.size() - first), MPI_CHAR, all.data(),
                  rest.data(), offsets.data(), MPI_CHAR, MPI_COMM_WORLD);
  for (int r = 0; r < size; ++r) out[r].append(all, offsets[r], rest[r]);
  return out;
}

#endif

// Length-prefixed records: "<length>:<text>" one after the other.
void append_record(std::string* out, std::string_view text) {
  *out += std::to_string(text.size());
  *out += ':';
  out->append(text);
}
std::string_view next_record(std::string_view all, size_t* at) {
  const size_t colon = all.find(':', *at);
  PAA_CHECK(colon != std::string_view::npos, "distributed_for: a record without its length");
  const size_t length = std::stoul(std::string(all.substr(*at, colon - *at)));
  PAA_CHECK(colon + 1 + length <= all.size(), "distributed_for: a record past the message");
  *at = colon + 1 + length;
  return all.substr(colon + 1, length);
}

}  // namespace

ProcessSession::ProcessSession(int* argc, char*** argv) {
#ifdef PAA_WITH_MPI
  PMPI_Init(argc, argv);
#endif
}

ProcessSession::~ProcessSession() {
#ifdef PAA_WITH_MPI
  if (mpi_running()) PMPI_Finalize();
#endif
}

int process_rank() {
#ifdef PAA_WITH_MPI
  if (mpi_running()) {
    int r = 0;
    PMPI_Comm_rank(MPI_COMM_WORLD, &r);
    return r;
  }
#endif
  return 0;
}

int process_count() {
#ifdef PAA_WITH_MPI
  if (mpi_running()) {
    int n = 1;
    PMPI_Comm_size(MPI_COMM_WORLD, &n);
    return n;
  }
#endif
  return 1;
}

std::vector<std::string> gather_texts_to_all(const std::string& mine) {
#ifdef PAA_WITH_MPI
  if (process_count() > 1) return gather_to_all(mine);
#endif
  return {mine};
}

void broadcast_text(std::string* text) {
#ifdef PAA_WITH_MPI
  if (process_count() > 1) {
    long length = static_cast<long>(text->size());
    PMPI_Bcast(&length, 1, MPI_LONG, 0, MPI_COMM_WORLD);
    text->resize(static_cast<size_t>(length));
    PMPI_Bcast(text->data(), as_count(text->size()), MPI_CHAR, 0, MPI_COMM_WORLD);
  }
#else
  (void)text;
#endif
}

namespace {

// The message a failed rank sends in place of its results: "1" and what the exception says.
std::string failure_message(const std::exception_ptr& error) {
  try {
    std::rethrow_exception(error);
  } catch (const std::exception& e) {
    return std::string("1") + e.what();
  } catch (...) {
    return "1an exception that is not a std::exception";
  }
}

}  // namespace

void on_root(const std::function<void()>& f) {
  if (process_count() == 1) return f();
  std::exception_ptr error;
  std::string message;
  if (process_rank() == 0) {
    try {
      f();
    } catch (...) {
      error = std::current_exception();
      message = failure_message(error);
    }
  }
  broadcast_text(&message);
  if (error) std::rethrow_exception(error);
  if (!message.empty()) throw std::runtime_error("rank 0: " + message.substr(1));
}

std::vector<long> distributed_for(long n, const LocalFor& local_for,
                                  const std::function<void(long)>& body,
                                  const std::function<std::string(long)>& encode,
                                  const std::function<void(long, std::string_view)>& decode,
                                  const std::function<std::vector<long>()>& local_sums) {
  const long size = process_count();
  if (size == 1) {
    local_for(n, body);
    return local_sums ? local_sums() : std::vector<long>();
  }
  const long rank = process_rank();
  // This rank's share: rank, rank + size, ...
  const long mine = n > rank ? (n - rank + size - 1) / size : 0;
  std::exception_ptr error;
  // The message: "1" and the error, or "0", the local sums (',' after each), ';' and the
  // results' records.
  std::string message;
  try {
    local_for(mine, [&](long k) { body(rank + k * size); });
    message = "0";
    if (local_sums) {
      for (long v : local_sums()) message += std::to_string(v) + ",";
    }
    message += ";";
    for (long k = 0; k < mine; ++k) append_record(&message, encode(rank + k * size));
  } catch (...) {
    error = std::current_exception();
    message = failure_message(error);
  }
  const std::vector<std::string> all = gather_texts_to_all(message);
  // A failure anywhere stops every rank (on the others: the first failed rank's message).
  if (error) std::rethrow_exception(error);
  for (long r = 0; r < size; ++r) {
    if (all[r].at(0) == '1')
      throw std::runtime_error("MPI rank " + std::to_string(r) + ": " + all[r].substr(1));
  }
  std::vector<long> sums;
  for (long r = 0; r < size; ++r) {
    const std::string_view text(all[r]);
    const size_t end = text.find(';');
    PAA_CHECK(end != std::string_view::npos, "distributed_for: a message without its sums");
    size_t k = 0;
    for (size_t at = 1; at < end; ++k) {
      const size_t comma = text.find(',', at);
      const long v = std::stol(std::string(text.substr(at, comma - at)));
      if (k == sums.size()) sums.push_back(0);
      sums[k] += v;
      at = comma + 1;
    }
    if (r == rank) continue;
    size_t at = end + 1;
    for (long i = r; i < n; i += size) decode(i, next_record(text, &at));
    PAA_CHECK(at == text.size(), "distributed_for: a message longer than its records");
  }
  return sums;
}

}  // namespace paa
