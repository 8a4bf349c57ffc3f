#include "framework/engine/pair_batch.hpp"

#include <atomic>

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#define COAGULUM_PAIR_AVX2 1
#endif

namespace coagulum {

namespace {

std::atomic<int> lanes_limit{8};

// The widest the processor has: 8 (AVX-512F), 4 (AVX2) or 1.
int lanes_here() {
#ifdef COAGULUM_PAIR_AVX2
  static const int lanes = __builtin_cpu_supports("avx512f") ? 8
                           : __builtin_cpu_supports("avx2")  ? 4
                                                             : 1;
  return lanes;
#else
  return 1;
#endif
}

// One entry at a time: Box<D>::separation's and NormalProfile::PairTable's
// operations, written out.
void separations_one(PairBatch& b, const double* x, const double* y, const double* z,
                     const PairImages& im) {
  for (std::size_t k = 0; k < b.m; ++k) {
    const std::size_t i = b.i[k], j = b.j[k];
    double d[3] = {x[j] - x[i], y[j] - y[i], im.dim == 3 ? z[j] - z[i] : 0.0};
    if (im.gradient >= 0) {
      const double n = Box<3>::periods(d[im.gradient], im.inv_L[im.gradient]);
      d[im.gradient] -= im.L[im.gradient] * n;
      d[im.flow] -= im.offset * n;
    }
    for (int a = 0; a < im.dim; ++a)
      if (im.plain & (1u << a)) d[a] = Box<3>::nearest_image(d[a], im.L[a], im.inv_L[a]);
    b.dx[k] = d[0];
    b.dy[k] = d[1];
    b.dz[k] = d[2];
    b.r2[k] = im.dim == 3 ? d[0] * d[0] + d[1] * d[1] + d[2] * d[2] : d[0] * d[0] + d[1] * d[1];
  }
}

void scale_one(PairBatch& b, const NormalProfile::PairTable& table, double r2_lo, double r2_max) {
  for (std::size_t k = 0; k < b.m; ++k) {
    if (!(b.r2[k] >= r2_lo)) continue;
    if (b.r2[k] >= r2_max) {
      b.dx[k] = b.dy[k] = b.dz[k] = 0.0;
      continue;
    }
    const double G = table(b.r2[k]);
    b.dx[k] = G * b.dx[k];
    b.dy[k] = G * b.dy[k];
    b.dz[k] = G * b.dz[k];
  }
}

#ifdef COAGULUM_PAIR_AVX2
// Four entries at a time. The positions of j are loaded one by one (a gather
// instruction was slower), so are the table's nodes: each lane's F_n, D_n and
// F_n+1, D_n+1 are two pairs of adjacent values, turned into four vectors.
__attribute__((target("avx2"))) inline __m256d periods4(__m256d d, __m256d inv_L) {
  const __m256d round = _mm256_set1_pd(6755399441055744.0);  // as Box::periods
  return _mm256_sub_pd(_mm256_add_pd(_mm256_mul_pd(d, inv_L), round), round);
}

// a[q[0]], ..., a[q[3]].
__attribute__((target("avx2"))) inline __m256d at(const double* a, const std::uint32_t* q) {
  return _mm256_set_pd(a[q[3]], a[q[2]], a[q[1]], a[q[0]]);
}

__attribute__((target("avx2"))) void separations_avx2(PairBatch& b, const double* x,
                                                      const double* y, const double* z,
                                                      const PairImages& im) {
  const bool three = im.dim == 3;
  __m256d L[3], inv_L[3];
  for (int a = 0; a < 3; ++a) {
    L[a] = _mm256_set1_pd(im.L[a]);
    inv_L[a] = _mm256_set1_pd(im.inv_L[a]);
  }
  const __m256d offset = _mm256_set1_pd(im.offset);
  for (std::size_t k = 0; k < b.m; k += 4) {
    const std::uint32_t* I = b.i + k;
    const std::uint32_t* J = b.j + k;
    __m256d d[3];
    d[0] = _mm256_sub_pd(at(x, J), at(x, I));
    d[1] = _mm256_sub_pd(at(y, J), at(y, I));
    d[2] = three ? _mm256_sub_pd(at(z, J), at(z, I)) : _mm256_setzero_pd();
    if (im.gradient >= 0) {
      const int g = im.gradient, f = im.flow;
      const __m256d n = periods4(d[g], inv_L[g]);
      d[g] = _mm256_sub_pd(d[g], _mm256_mul_pd(L[g], n));
      d[f] = _mm256_sub_pd(d[f], _mm256_mul_pd(offset, n));
    }
    for (int a = 0; a < 3; ++a)
      if (im.plain & (1u << a))
        d[a] = _mm256_sub_pd(d[a], _mm256_mul_pd(L[a], periods4(d[a], inv_L[a])));
    __m256d r2 = _mm256_add_pd(_mm256_mul_pd(d[0], d[0]), _mm256_mul_pd(d[1], d[1]));
    if (three) r2 = _mm256_add_pd(r2, _mm256_mul_pd(d[2], d[2]));
    _mm256_store_pd(b.dx + k, d[0]);
    _mm256_store_pd(b.dy + k, d[1]);
    _mm256_store_pd(b.dz + k, d[2]);
    _mm256_store_pd(b.r2 + k, r2);
  }
}

__attribute__((target("avx2"))) void scale_avx2(PairBatch& b, const NormalProfile::PairTable& table,
                                                double r2_lo, double r2_max) {
  constexpr std::uint64_t kMantissa = 0x000FFFFFFFFFFFFFull, kOne = 0x3FF0000000000000ull;
  const __m256d one = _mm256_set1_pd(1.0), two = _mm256_set1_pd(2.0), three = _mm256_set1_pd(3.0),
                minus_two = _mm256_set1_pd(-2.0);
  const __m256i mantissa_bits = _mm256_set1_epi64x(static_cast<long long>(kMantissa)),
                one_bits = _mm256_set1_epi64x(static_cast<long long>(kOne)),
                bias = _mm256_set1_epi64x(1023),
                nodes = _mm256_set1_epi64x(static_cast<long long>(table.per_block + 1));
  const int shift = table.shift;
  const __m128i up = _mm_cvtsi32_si128(shift), down = _mm_cvtsi32_si128(52 - shift);
  const auto* seg = table.seg;
  const __m256d from = _mm256_set1_pd(r2_lo), range = _mm256_set1_pd(r2_max);
  for (std::size_t k = 0; k < b.m; k += 4) {
    const __m256d r2 = _mm256_load_pd(b.r2 + k);
    // The segment: the last whose start r2 reaches, as the table picks it.
    __m256d s0 = _mm256_set1_pd(seg[0].s0), inv_w = _mm256_set1_pd(seg[0].inv_w);
    __m256i last = _mm256_set1_epi64x(static_cast<long long>(seg[0].blocks) - 1),
            offset = _mm256_set1_epi64x(static_cast<long long>(seg[0].offset));
    for (std::size_t s = 1; s < table.segments; ++s) {
      const __m256d in = _mm256_cmp_pd(r2, _mm256_set1_pd(seg[s].s0), _CMP_GE_OQ);
      s0 = _mm256_blendv_pd(s0, _mm256_set1_pd(seg[s].s0), in);
      inv_w = _mm256_blendv_pd(inv_w, _mm256_set1_pd(seg[s].inv_w), in);
      const __m256i in_i = _mm256_castpd_si256(in);
      last = _mm256_blendv_epi8(last, _mm256_set1_epi64x(static_cast<long long>(seg[s].blocks) - 1),
                                in_i);
      offset = _mm256_blendv_epi8(offset, _mm256_set1_epi64x(static_cast<long long>(seg[s].offset)),
                                  in_i);
    }
    // q below 1 (below the table) is taken as 1: those lanes are not used.
    const __m256d q =
        _mm256_max_pd(_mm256_add_pd(_mm256_mul_pd(_mm256_sub_pd(r2, s0), inv_w), one), one);
    const __m256i bits = _mm256_castpd_si256(q);
    const __m256i block = _mm256_sub_epi64(_mm256_srli_epi64(bits, 52), bias);
    const __m256i beyond = _mm256_cmpgt_epi64(block, last);
    const __m256i kept = _mm256_blendv_epi8(block, last, beyond);  // an interval that exists
    const __m256i mantissa = _mm256_and_si256(bits, mantissa_bits);
    const __m256i interval = _mm256_srl_epi64(mantissa, down);
    const __m256d t = _mm256_sub_pd(
        _mm256_castsi256_pd(_mm256_or_si256(
            _mm256_and_si256(_mm256_sll_epi64(mantissa, up), mantissa_bits), one_bits)),
        one);
    const __m256i node = _mm256_slli_epi64(
        _mm256_add_epi64(_mm256_add_epi64(offset, _mm256_mul_epu32(kept, nodes)), interval), 1);
    const __m128i lo = _mm256_castsi256_si128(node), hi = _mm256_extracti128_si256(node, 1);
    const double* c0 = table.FD + _mm_cvtsi128_si64(lo);
    const double* c1 = table.FD + _mm_extract_epi64(lo, 1);
    const double* c2 = table.FD + _mm_cvtsi128_si64(hi);
    const double* c3 = table.FD + _mm_extract_epi64(hi, 1);
    // Lanes 0 and 2, 1 and 3 side by side: (F_n, D_n) and (F_n+1, D_n+1).
    const __m256d a01 =
        _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(c0)), _mm_loadu_pd(c2), 1);
    const __m256d b01 =
        _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(c1)), _mm_loadu_pd(c3), 1);
    const __m256d a23 =
        _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(c0 + 2)), _mm_loadu_pd(c2 + 2), 1);
    const __m256d b23 =
        _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(c1 + 2)), _mm_loadu_pd(c3 + 2), 1);
    const __m256d F0 = _mm256_unpacklo_pd(a01, b01), D0 = _mm256_unpackhi_pd(a01, b01);
    const __m256d F1 = _mm256_unpacklo_pd(a23, b23), D1 = _mm256_unpackhi_pd(a23, b23);
    // The cubic Hermite of PairTable, term by term in its order.
    const __m256d t2 = _mm256_mul_pd(t, t), t3 = _mm256_mul_pd(t2, t);
    const __m256d h00 =
        _mm256_add_pd(_mm256_sub_pd(_mm256_mul_pd(two, t3), _mm256_mul_pd(three, t2)), one);
    const __m256d h10 = _mm256_add_pd(_mm256_sub_pd(t3, _mm256_mul_pd(two, t2)), t);
    const __m256d h01 = _mm256_add_pd(_mm256_mul_pd(minus_two, t3), _mm256_mul_pd(three, t2));
    const __m256d h11 = _mm256_sub_pd(t3, t2);
    __m256d G =
        _mm256_add_pd(_mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(h00, F0), _mm256_mul_pd(h10, D0)),
                                    _mm256_mul_pd(h01, F1)),
                      _mm256_mul_pd(h11, D1));
    G = _mm256_andnot_pd(_mm256_castsi256_pd(beyond), G);  // beyond the table: 0
    // The lanes from r2_lo take (F/r) d, those at r2_max and beyond +0 (not
    // 0 d, which an infinite d would make a NaN), the others keep d.
    const __m256d covered = _mm256_cmp_pd(r2, from, _CMP_GE_OQ);
    const __m256d out_of_range = _mm256_cmp_pd(r2, range, _CMP_GE_OQ);
    for (double* d : {b.dx + k, b.dy + k, b.dz + k}) {
      const __m256d v = _mm256_load_pd(d);
      const __m256d scaled = _mm256_blendv_pd(v, _mm256_mul_pd(G, v), covered);
      _mm256_store_pd(d, _mm256_andnot_pd(out_of_range, scaled));
    }
  }
}

// Eight entries at a time (AVX-512F): the operations of the four-wide
// passes, lane by lane. (GCC 12 takes the intrinsics' own undefined
// start values for uninitialised variables: its warnings are off here.)
#if !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
__attribute__((target("avx512f"))) inline __m512d periods8(__m512d d, __m512d inv_L) {
  const __m512d round = _mm512_set1_pd(6755399441055744.0);  // as Box::periods
  return _mm512_sub_pd(_mm512_add_pd(_mm512_mul_pd(d, inv_L), round), round);
}

__attribute__((target("avx512f"))) inline __m512d at8(const double* a, const std::uint32_t* q) {
  return _mm512_set_pd(a[q[7]], a[q[6]], a[q[5]], a[q[4]], a[q[3]], a[q[2]], a[q[1]], a[q[0]]);
}

__attribute__((target("avx512f"))) void separations_avx512(PairBatch& b, const double* x,
                                                           const double* y, const double* z,
                                                           const PairImages& im) {
  const bool three = im.dim == 3;
  __m512d L[3], inv_L[3];
  for (int a = 0; a < 3; ++a) {
    L[a] = _mm512_set1_pd(im.L[a]);
    inv_L[a] = _mm512_set1_pd(im.inv_L[a]);
  }
  const __m512d offset = _mm512_set1_pd(im.offset);
  for (std::size_t k = 0; k < b.m; k += 8) {
    const std::uint32_t* I = b.i + k;
    const std::uint32_t* J = b.j + k;
    __m512d d[3];
    d[0] = _mm512_sub_pd(at8(x, J), at8(x, I));
    d[1] = _mm512_sub_pd(at8(y, J), at8(y, I));
    d[2] = three ? _mm512_sub_pd(at8(z, J), at8(z, I)) : _mm512_setzero_pd();
    if (im.gradient >= 0) {
      const int g = im.gradient, f = im.flow;
      const __m512d n = periods8(d[g], inv_L[g]);
      d[g] = _mm512_sub_pd(d[g], _mm512_mul_pd(L[g], n));
      d[f] = _mm512_sub_pd(d[f], _mm512_mul_pd(offset, n));
    }
    for (int a = 0; a < 3; ++a)
      if (im.plain & (1u << a))
        d[a] = _mm512_sub_pd(d[a], _mm512_mul_pd(L[a], periods8(d[a], inv_L[a])));
    __m512d r2 = _mm512_add_pd(_mm512_mul_pd(d[0], d[0]), _mm512_mul_pd(d[1], d[1]));
    if (three) r2 = _mm512_add_pd(r2, _mm512_mul_pd(d[2], d[2]));
    _mm512_storeu_pd(b.dx + k, d[0]);
    _mm512_storeu_pd(b.dy + k, d[1]);
    _mm512_storeu_pd(b.dz + k, d[2]);
    _mm512_storeu_pd(b.r2 + k, r2);
  }
}

// The four table values from FD + at[a] and from FD + at[c], side by side.
__attribute__((target("avx512f"))) inline __m512d nodes_of(const double* FD, const std::int64_t* at,
                                                           int a, int c) {
  return _mm512_insertf64x4(_mm512_castpd256_pd512(_mm256_loadu_pd(FD + at[a])),
                            _mm256_loadu_pd(FD + at[c]), 1);
}

__attribute__((target("avx512f"))) void scale_avx512(PairBatch& b,
                                                     const NormalProfile::PairTable& table,
                                                     double r2_lo, double r2_max) {
  constexpr std::uint64_t kMantissa = 0x000FFFFFFFFFFFFFull, kOne = 0x3FF0000000000000ull;
  const __m512d one = _mm512_set1_pd(1.0), two = _mm512_set1_pd(2.0), three = _mm512_set1_pd(3.0),
                minus_two = _mm512_set1_pd(-2.0);
  const __m512i mantissa_bits = _mm512_set1_epi64(static_cast<long long>(kMantissa)),
                one_bits = _mm512_set1_epi64(static_cast<long long>(kOne)),
                bias = _mm512_set1_epi64(1023),
                nodes = _mm512_set1_epi64(static_cast<long long>(table.per_block + 1));
  const int shift = table.shift;
  const __m128i up = _mm_cvtsi32_si128(shift), down = _mm_cvtsi32_si128(52 - shift);
  const auto* seg = table.seg;
  const __m512d from = _mm512_set1_pd(r2_lo), range = _mm512_set1_pd(r2_max);
  alignas(64) std::int64_t node_at[8];
  for (std::size_t k = 0; k < b.m; k += 8) {
    const __m512d r2 = _mm512_loadu_pd(b.r2 + k);
    // The segment: the last whose start r2 reaches, as the table picks it.
    __m512d s0 = _mm512_set1_pd(seg[0].s0), inv_w = _mm512_set1_pd(seg[0].inv_w);
    __m512i last = _mm512_set1_epi64(static_cast<long long>(seg[0].blocks) - 1),
            offset = _mm512_set1_epi64(static_cast<long long>(seg[0].offset));
    for (std::size_t s = 1; s < table.segments; ++s) {
      const __mmask8 in = _mm512_cmp_pd_mask(r2, _mm512_set1_pd(seg[s].s0), _CMP_GE_OQ);
      s0 = _mm512_mask_blend_pd(in, s0, _mm512_set1_pd(seg[s].s0));
      inv_w = _mm512_mask_blend_pd(in, inv_w, _mm512_set1_pd(seg[s].inv_w));
      last = _mm512_mask_blend_epi64(in, last,
                                     _mm512_set1_epi64(static_cast<long long>(seg[s].blocks) - 1));
      offset = _mm512_mask_blend_epi64(in, offset,
                                       _mm512_set1_epi64(static_cast<long long>(seg[s].offset)));
    }
    // q below 1 (below the table) is taken as 1: those lanes are not used.
    const __m512d q =
        _mm512_max_pd(_mm512_add_pd(_mm512_mul_pd(_mm512_sub_pd(r2, s0), inv_w), one), one);
    const __m512i bits = _mm512_castpd_si512(q);
    const __m512i block = _mm512_sub_epi64(_mm512_srli_epi64(bits, 52), bias);
    const __mmask8 beyond = _mm512_cmpgt_epi64_mask(block, last);
    const __m512i kept = _mm512_mask_blend_epi64(beyond, block, last);  // an interval that exists
    const __m512i mantissa = _mm512_and_si512(bits, mantissa_bits);
    const __m512i interval = _mm512_srl_epi64(mantissa, down);
    const __m512d t = _mm512_sub_pd(
        _mm512_castsi512_pd(_mm512_or_si512(
            _mm512_and_si512(_mm512_sll_epi64(mantissa, up), mantissa_bits), one_bits)),
        one);
    const __m512i node = _mm512_slli_epi64(
        _mm512_add_epi64(_mm512_add_epi64(offset, _mm512_mul_epu32(kept, nodes)), interval), 1);
    _mm512_store_si512(node_at, node);
    // Each lane's F_n, D_n, F_n+1, D_n+1 (four adjacent values), lanes
    // 0, 2 | 1, 3 | 4, 6 | 5, 7 side by side, then turned into four vectors.
    const double* FD = table.FD;
    const __m512d z0 = nodes_of(FD, node_at, 0, 2), z1 = nodes_of(FD, node_at, 1, 3),
                  z2 = nodes_of(FD, node_at, 4, 6), z3 = nodes_of(FD, node_at, 5, 7);
    const __m512d lo01 = _mm512_unpacklo_pd(z0, z1), hi01 = _mm512_unpackhi_pd(z0, z1);
    const __m512d lo45 = _mm512_unpacklo_pd(z2, z3), hi45 = _mm512_unpackhi_pd(z2, z3);
    const __m512d F0 = _mm512_shuffle_f64x2(lo01, lo45, 0x88);
    const __m512d F1 = _mm512_shuffle_f64x2(lo01, lo45, 0xDD);
    const __m512d D0 = _mm512_shuffle_f64x2(hi01, hi45, 0x88);
    const __m512d D1 = _mm512_shuffle_f64x2(hi01, hi45, 0xDD);
    // The cubic Hermite of PairTable, term by term in its order.
    const __m512d t2 = _mm512_mul_pd(t, t), t3 = _mm512_mul_pd(t2, t);
    const __m512d h00 =
        _mm512_add_pd(_mm512_sub_pd(_mm512_mul_pd(two, t3), _mm512_mul_pd(three, t2)), one);
    const __m512d h10 = _mm512_add_pd(_mm512_sub_pd(t3, _mm512_mul_pd(two, t2)), t);
    const __m512d h01 = _mm512_add_pd(_mm512_mul_pd(minus_two, t3), _mm512_mul_pd(three, t2));
    const __m512d h11 = _mm512_sub_pd(t3, t2);
    __m512d G =
        _mm512_add_pd(_mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(h00, F0), _mm512_mul_pd(h10, D0)),
                                    _mm512_mul_pd(h01, F1)),
                      _mm512_mul_pd(h11, D1));
    G = _mm512_maskz_mov_pd(static_cast<__mmask8>(~beyond), G);  // beyond the table: +0
    // The lanes from r2_lo take (F/r) d, those at r2_max and beyond +0,
    // the others keep d.
    const __mmask8 covered = _mm512_cmp_pd_mask(r2, from, _CMP_GE_OQ);
    const __mmask8 inside = static_cast<__mmask8>(~_mm512_cmp_pd_mask(r2, range, _CMP_GE_OQ));
    for (double* d : {b.dx + k, b.dy + k, b.dz + k}) {
      const __m512d v = _mm512_loadu_pd(d);
      const __m512d scaled = _mm512_mask_blend_pd(covered, v, _mm512_mul_pd(G, v));
      _mm512_storeu_pd(d, _mm512_maskz_mov_pd(inside, scaled));
    }
  }
}
#if !defined(__clang__)
#pragma GCC diagnostic pop
#endif
#endif

}  // namespace

void separations(PairBatch& b, const double* x, const double* y, const double* z,
                 const PairImages& im) {
#ifdef COAGULUM_PAIR_AVX2
  const int lanes = pair_lanes();
  if (lanes == 8) {
    separations_avx512(b, x, y, z, im);
    return;
  }
  if (lanes == 4) {
    separations_avx2(b, x, y, z, im);
    return;
  }
#endif
  separations_one(b, x, y, z, im);
}

bool scale_by_normal(PairBatch& b, const NormalProfile::PairTable& table, double r2_lo,
                     double r2_max) {
  if (table.segments == 0 || table.shift < 0 || !(table.seg[0].s0 <= r2_lo)) return false;
  for (std::size_t s = 0; s < table.segments; ++s)
    if (table.seg[s].blocks == 0) return false;  // no interval to read
#ifdef COAGULUM_PAIR_AVX2
  const int lanes = pair_lanes();
  if (lanes == 8) {
    scale_avx512(b, table, r2_lo, r2_max);
    return true;
  }
  if (lanes == 4) {
    scale_avx2(b, table, r2_lo, r2_max);
    return true;
  }
#endif
  scale_one(b, table, r2_lo, r2_max);
  return true;
}

int pair_lanes() {
  const int here = lanes_here(), most = lanes_limit.load(std::memory_order_relaxed);
  return here <= most ? here : most >= 4 && here >= 4 ? 4 : 1;
}
void set_pair_lanes(int most) { lanes_limit.store(most, std::memory_order_relaxed); }

}  // namespace coagulum
