// SparseRows' appended entries, and the transport stencil's deep rows (appended, not looked up)
// against the general code's rows.
#include <gtest/gtest.h>

#include <array>
#include <cstddef>
#include <tuple>
#include <vector>

#include "core/error.hpp"
#include "flow/box_grid.hpp"
#include "flow/geometry.hpp"
#include "flow/layout.hpp"
#include "flow/sparse_rows.hpp"
#include "flow/transport_stencil.hpp"

namespace carena::flow {
namespace {

// Appended entries are not in the column index: the next row finds none of the earlier row's
// columns (its add() starts new entries there), find() sees only what add() made, and add()
// after append() in one row is refused (it could not find the appended columns).
TEST(SparseRows, AppendedEntriesStayOutOfTheIndexAndRowsDoNotMixTheTwo) {
  SparseRows a(4);
  a.begin_row(0);
  a.add(0, 1.0);
  EXPECT_EQ(a.find(0), 0);
  EXPECT_EQ(a.find(2), -1);
  a.append(2, 3.0);
  a.append(3, 4.0);
  EXPECT_EQ(a.row_size(), 3U);
  a.entry(a.find(0)) += 0.5;
  EXPECT_THROW(a.add(1, 1.0), Error);
  a.begin_row(1);
  EXPECT_EQ(a.find(0), -1);  // row 0's entry
  a.add(2, 5.0);
  a.add(0, 6.0);
  a.add(2, 1.0);  // summed
  a.begin_row(3);
  a.add(3, 7.0);
  a.finish();
  EXPECT_EQ(a.ptr(), (std::vector<int>{0, 3, 5, 5, 6}));
  EXPECT_EQ(a.cols(), (std::vector<int>{0, 2, 3, 2, 0, 3}));
  EXPECT_EQ(a.values(), (std::vector<double>{1.5, 3.0, 4.0, 6.0, 6.0, 7.0}));
}

// On a uniform box (uniform metrics) with a flow whose components have both signs (both upwind
// stencils carry weight) and a viscosity that varies in j and k and alternates in i, the points
// (2, 4, 4) and (4, 4, 4) see the same values around them. The second, three or more points
// inside in every direction, takes the deep path (appended entries: the row then refuses add());
// the first, two points in from the imin face, takes the general code (neighbour by neighbour,
// entries looked up) with the same second-order stencils. Their rows must agree entry by entry,
// in the same order, to the bit, once shifted by the two points' distance (the viscosity's
// gradient in j and k tells the faces above a point from those below it).
TEST(TransportStencil, DeepRowsAreTheGeneralCodesRows) {
  BoxSpec box;
  box.points = {9, 9, 9};
  box.upper = {1.0, 1.0, 1.0};
  box.thin = false;
  const grid::Block block = make_box(box);
  const Layout layout(block);
  const Geometry geometry(block, layout);
  const std::size_t n = layout.size();
  std::array<std::vector<double>, 3> contravariant{
      std::vector<double>(n, 0.7), std::vector<double>(n, -0.4), std::vector<double>(n, 0.25)};
  std::vector<double> nu(n);
  for (int k = 0; k < 9; ++k) {
    for (int j = 0; j < 9; ++j) {
      for (int i = 0; i < 9; ++i)
        nu[layout.index(0, i, j, k)] = 0.03 + 0.01 * (i % 2) + 0.002 * j + 0.003 * k;
    }
  }
  const auto row = [&](int i, int j, int k) {
    const std::size_t q = layout.index(0, i, j, k);
    SparseRows a(n);
    a.begin_row(q);
    a.add(static_cast<long>(q), 2.0);  // a time term first, as the assemblies have
    RowSink sink{&a};
    add_convection_diffusion(geometry, ConvectionScheme::SecondOrderUpwind, contravariant, nu, q,
                             sink);
    bool appended = false;  // (the deep path's rows take no add())
    try {
      a.add(static_cast<long>(q), 0.0);
    } catch (const Error&) {
      appended = true;
    }
    a.finish();
    std::vector<long> cols;
    for (int e = a.ptr()[q]; e < a.ptr()[q + 1]; ++e) {
      cols.push_back(a.cols()[static_cast<std::size_t>(e)] - static_cast<long>(q));
    }
    const std::vector<double> values(a.values().begin() + a.ptr()[q],
                                     a.values().begin() + a.ptr()[q + 1]);
    return std::tuple{cols, values, appended};
  };
  const auto [deep_cols, deep_values, deep_appended] = row(4, 4, 4);
  const auto [cols, values, appended] = row(2, 4, 4);
  EXPECT_TRUE(deep_appended);
  EXPECT_FALSE(appended);
  EXPECT_EQ(deep_cols.size(), 13U);  // the diagonal and four neighbours in each direction
  EXPECT_EQ(deep_cols, cols);
  EXPECT_EQ(deep_values, values);
}

}  // namespace
}  // namespace carena::flow
