#include "overset/lagged_assembler.hpp"

#include "core/error.hpp"

namespace carena::overset {

LaggedAssembler::LaggedAssembler(AssemblyOptions options) : assembler_(options) {}

LaggedAssembler::LaggedAssembler(const Assembler& assembler) : assembler_(assembler) {}

LaggedAssembler::~LaggedAssembler() {
  if (thread_.joinable()) thread_.join();
}

void LaggedAssembler::start(const std::vector<BlockView>& positions) {
  if (thread_.joinable()) {
    throw Error("overset: a lagged assembly is still running; call wait() before start()");
  }
  snapshots_.assign(positions.size(), {});
  views_ = positions;
  for (std::size_t b = 0; b < positions.size(); ++b) {
    const BlockView& v = positions[b];
    Snapshot& s = snapshots_[b];
    s.x.assign(v.x, v.x + v.size());
    s.y.assign(v.y, v.y + v.size());
    s.z.assign(v.z, v.z + v.size());
    views_[b].x = s.x.data();
    views_[b].y = s.y.data();
    views_[b].z = s.z.data();
    if (v.iblank != nullptr) {
      s.iblank.assign(v.iblank, v.iblank + v.size());
      views_[b].iblank = s.iblank.data();
    }
  }
  error_ = nullptr;
  thread_ = std::thread([this] {
    try {
      result_ = assembler_.assemble(views_);
    } catch (...) {
      error_ = std::current_exception();
    }
  });
}

Connectivity LaggedAssembler::wait() {
  if (!thread_.joinable()) throw Error("overset: wait() without a running lagged assembly");
  thread_.join();
  if (error_) std::rethrow_exception(error_);
  return std::move(result_);
}

}  // namespace carena::overset
