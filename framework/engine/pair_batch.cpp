#include "framework/engine/pair_batch.hpp"

#include <atomic>

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#define COAGULUM_PAIR_AVX2 1
#endif

namespace coagulum {

namespace {

std::atomic<bool> simd_off{false};

bool has_avx2() {
#ifdef COAGULUM_PAIR_AVX2
  static const bool yes = __builtin_cpu_supports("avx2");
  return yes;
#else
  return false;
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
#endif

}  // namespace

void separations(PairBatch& b, const double* x, const double* y, const double* z,
                 const PairImages& im) {
#ifdef COAGULUM_PAIR_AVX2
  if (pair_simd()) {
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
  if (pair_simd()) {
    scale_avx2(b, table, r2_lo, r2_max);
    return true;
  }
#endif
  scale_one(b, table, r2_lo, r2_max);
  return true;
}

bool pair_simd() { return has_avx2() && !simd_off.load(std::memory_order_relaxed); }
void set_pair_simd(bool on) { simd_off.store(!on, std::memory_order_relaxed); }

}  // namespace coagulum
