#include "overset/donor_search.hpp"

#include <algorithm>
#include <cmath>

namespace carena::overset {

namespace {
std::size_t u(int v) {
  return static_cast<std::size_t>(v);
}
}  // namespace

void DonorSearch::reset() {
  dims_.clear();
  warm_.clear();
  group_hits_.clear();
  group_shape_.clear();
}

std::vector<DonorSearch::Hit> DonorSearch::search_pair(const BlockView& a,
                                                       const CellLocator& locator,
                                                       const std::vector<std::uint8_t>* skip,
                                                       std::vector<std::int64_t>* warm,
                                                       std::size_t& warm_hits) const {
  std::vector<Hit> hits;
  std::int64_t hint = -1;  // the donor of the previous point of the sweep
  const auto& bounds = locator.bounds();
  for (std::size_t p = 0; p < a.size(); ++p) {
    if (skip != nullptr && (*skip)[p] != 0) continue;
    const Eigen::Vector3d x = a.point(p);
    if (!bounds.contains(x)) {
      if (warm != nullptr) (*warm)[p] = -1;
      continue;
    }
    CellHit hit;
    bool found = false;
    if (warm != nullptr && (*warm)[p] >= 0) {
      found = locator.walk(x, (*warm)[p], hit);
      if (found) ++warm_hits;
    }
    if (!found) found = locator.find(x, hint, hit);
    if (warm != nullptr) (*warm)[p] = found ? hit.cell : -1;
    if (!found) continue;
    hint = hit.cell;
    hits.push_back({static_cast<std::uint32_t>(p), hit.cell, hit.uvw});
  }
  return hits;
}

bool DonorSearch::group_is_rigid(int group, const std::vector<BlockView>& blocks) {
  std::vector<Eigen::Vector3d> samples;
  for (const auto& b : blocks) {
    if (b.group != group) continue;
    for (std::size_t p : {std::size_t{0}, b.size() / 3, 2 * b.size() / 3, b.size() - 1}) {
      samples.push_back(b.point(p));
    }
  }
  std::vector<double> shape;
  double scale = 0.0;
  for (std::size_t s = 0; s < samples.size(); ++s)
    for (std::size_t t = s + 1; t < samples.size(); ++t) {
      shape.push_back((samples[s] - samples[t]).norm());
      scale = std::max(scale, shape.back());
    }
  auto it = group_shape_.find(group);
  bool rigid = it != group_shape_.end() && it->second.size() == shape.size();
  for (std::size_t n = 0; rigid && n < shape.size(); ++n) {
    rigid = std::abs(shape[n] - it->second[n]) <= 1e-10 * scale;
  }
  group_shape_[group] = shape;
  return rigid;
}

std::vector<CandidateList> DonorSearch::run(const std::vector<BlockView>& blocks,
                                            const std::vector<std::vector<std::uint8_t>>& hole,
                                            Counts& counts) {
  std::vector<std::array<int, 3>> dims;
  for (const auto& b : blocks) dims.push_back(b.dims);
  if (dims != dims_) reset();
  dims_ = dims;
  const std::size_t nb = blocks.size();
  std::vector<std::unique_ptr<CellLocator>> locators;
  for (const auto& b : blocks)
    locators.push_back(std::make_unique<CellLocator>(b, options_.stride));
  std::map<int, bool> rigid;
  for (const auto& b : blocks) {
    if (!rigid.contains(b.group))
      rigid[b.group] = options_.reuse_group && group_is_rigid(b.group, blocks);
  }

  // Hits of every pair, then the candidates whose donor cell is free of holes.
  std::vector<CandidateList> out(nb);
  std::vector<std::vector<std::pair<int, std::vector<Hit>>>> pair_hits(nb);
  for (std::size_t a = 0; a < nb; ++a) {
    for (std::size_t b = 0; b < nb; ++b) {
      if (a == b || locators[a]->bounds().intersection(locators[b]->bounds()).isEmpty()) continue;
      const auto& joined = blocks[a].joined;
      if (std::find(joined.begin(), joined.end(), static_cast<int>(b)) != joined.end()) continue;
      const std::pair<int, int> key{static_cast<int>(a), static_cast<int>(b)};
      const bool same_group = blocks[a].group == blocks[b].group;
      std::vector<Hit> hits;
      if (same_group && options_.reuse_group && rigid[blocks[a].group] &&
          group_hits_.contains(key)) {
        hits = group_hits_[key];
        ++counts.group_cache_hits;
      } else {
        std::vector<std::int64_t>* warm = nullptr;
        if (options_.warm_start && !same_group) {
          auto& w = warm_[key];
          w.resize(blocks[a].size(), -1);
          warm = &w;
        }
        // Within a group every point is searched (holes change as other groups move).
        hits = search_pair(blocks[a], *locators[b], same_group ? nullptr : &hole[a], warm,
                           counts.warm_hits);
        if (same_group && options_.reuse_group) group_hits_[key] = hits;
      }
      pair_hits[a].emplace_back(static_cast<int>(b), std::move(hits));
    }
  }
  for (std::size_t a = 0; a < nb; ++a) {
    CandidateList& list = out[a];
    list.offset.assign(blocks[a].size() + 1, 0);
    for (const auto& [b, hits] : pair_hits[a]) {
      const BlockView& donor = blocks[u(b)];
      for (const Hit& h : hits) {
        if (hole[a][h.point] != 0) continue;
        bool free = true;
        for (std::size_t n : donor.cell_nodes(static_cast<std::size_t>(h.cell))) {
          free = free && hole[u(b)][n] == 0;
        }
        if (free) ++list.offset[h.point + 1];
      }
    }
    for (std::size_t p = 0; p < blocks[a].size(); ++p) list.offset[p + 1] += list.offset[p];
    list.items.resize(list.offset.back());
    std::vector<std::size_t> fill(list.offset.begin(), list.offset.end() - 1);
    for (const auto& [b, hits] : pair_hits[a]) {
      const BlockView& donor = blocks[u(b)];
      for (const Hit& h : hits) {
        if (hole[a][h.point] != 0) continue;
        bool free = true;
        for (std::size_t n : donor.cell_nodes(static_cast<std::size_t>(h.cell))) {
          free = free && hole[u(b)][n] == 0;
        }
        if (free) list.items[fill[h.point]++] = {b, h.cell, h.uvw};
      }
    }
    counts.candidates += list.items.size();
  }
  return out;
}

}  // namespace carena::overset
