/* delaunay_cgal.cpp — Delaunay tetrahedralization of the particle centres (ldpm.md §3).
 *
 * The only C++ translation unit of lasr: a thin shim around CGAL's
 * Delaunay_triangulation_3 with the Exact_predicates_inexact_constructions_kernel
 * (exact orientation / in-sphere predicates, so no flat or inverted cells even for
 * the co-planar boundary nodes).  Points are inserted with their index as vertex
 * info through the range insert, which sorts them along a Hilbert curve first
 * (expected O(n log n)).  Finite cells only are returned, each re-ordered if needed
 * so that CGAL::orientation(p0, p1, p2, p3) == POSITIVE.  No exception crosses into C:
 * every one is caught and turned into a status.
 */
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <utility>
#include <vector>

#include <gsl/gsl_rng.h>

extern "C" {
#include "lasr/geom.h"
}

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Triangulation_vertex_base_with_info_3<int64_t, K> Vb;
typedef CGAL::Delaunay_triangulation_cell_base_3<K> Cb;
typedef CGAL::Triangulation_data_structure_3<Vb, Cb> Tds;
typedef CGAL::Delaunay_triangulation_3<K, Tds> Delaunay;
typedef K::Point_3 Point;

int triangulate(lasr_ctx *ctx, int64_t n, const double *x, int64_t *n_tets, int64_t **tet_out)
{
    std::vector<std::pair<Point, int64_t>> pts;
    pts.reserve((size_t)n);
    for (int64_t i = 0; i < n; i++)
        pts.emplace_back(Point(x[3 * i], x[3 * i + 1], x[3 * i + 2]), i);

    Delaunay dt(pts.begin(), pts.end());
    std::vector<std::pair<Point, int64_t>>().swap(pts);

    if (dt.dimension() < 3)
        return lasr_error(ctx, LASR_ERR_INPUT,
                          "Delaunay: the %lld points span only %d dimension(s)", (long long)n,
                          dt.dimension());
    if ((int64_t)dt.number_of_vertices() != n)
        return lasr_error(ctx, LASR_ERR_INPUT,
                          "Delaunay: %lld of %lld points are duplicates (coincident centres)",
                          (long long)(n - (int64_t)dt.number_of_vertices()), (long long)n);

    size_t nc = dt.number_of_finite_cells();
    int64_t *tet = (int64_t *)malloc((4 * nc + 1) * sizeof *tet);
    if (!tet)
        return lasr_error(ctx, LASR_ERR_NOMEM, "Delaunay: out of memory for %zu tetrahedra", nc);
    size_t k = 0;
    for (auto c = dt.finite_cells_begin(); c != dt.finite_cells_end(); ++c, ++k) {
        Delaunay::Vertex_handle v[4] = {c->vertex(0), c->vertex(1), c->vertex(2), c->vertex(3)};
        CGAL::Orientation o =
            CGAL::orientation(v[0]->point(), v[1]->point(), v[2]->point(), v[3]->point());
        if (o == CGAL::COPLANAR) {
            free(tet);
            return lasr_error(ctx, LASR_ERR_NUMERIC, "Delaunay: flat cell among %lld points",
                              (long long)n);
        }
        if (o == CGAL::NEGATIVE)
            std::swap(v[2], v[3]);
        for (int a = 0; a < 4; a++)
            tet[4 * k + a] = v[a]->info();
    }
    *n_tets = (int64_t)nc;
    *tet_out = tet;
    return LASR_OK;
}

} // namespace

extern "C" int lasr_delaunay(lasr_ctx *ctx, int64_t n, const double *x, int64_t *n_tets,
                             int64_t **tet)
{
    *n_tets = 0;
    *tet = NULL;
    if (n < 4)
        return lasr_error(ctx, LASR_ERR_INPUT, "Delaunay: need at least 4 points, got %lld",
                          (long long)n);
    try {
        return triangulate(ctx, n, x, n_tets, tet);
    } catch (const std::bad_alloc &) {
        return lasr_error(ctx, LASR_ERR_NOMEM, "Delaunay: out of memory for %lld points",
                          (long long)n);
    } catch (const std::exception &e) {
        return lasr_error(ctx, LASR_ERR_INTERNAL, "Delaunay (CGAL) failed: %s", e.what());
    } catch (...) {
        return lasr_error(ctx, LASR_ERR_INTERNAL, "Delaunay (CGAL) failed with an unknown exception");
    }
}
