#pragma once
// The composer's only source of randomness. std::mt19937 + std::uniform_*_distribution are not
// specified bit-for-bit across standard libraries, so the same seed could give another room elsewhere;
// splitmix64 and the conversions below are fully specified here.
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace sg::synth {

class Rng {
  public:
    explicit Rng(uint64_t seed) : state_(seed) {}

    uint64_t next() {
        uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    // [0, 1) with 53 random bits.
    double uniform() { return double(next() >> 11) * (1.0 / 9007199254740992.0); }
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
    // [0, n); n > 0. The modulo bias is below 2^-40 for the small n used here.
    uint64_t below(uint64_t n) { return next() % n; }
    int range(int lo, int hi_inclusive) { return lo + int(below(uint64_t(hi_inclusive - lo + 1))); }
    bool chance(double p) { return uniform() < p; }
    template <class T> const T& pick(const std::vector<T>& v) { return v[size_t(below(v.size()))]; }
    template <class T> void shuffle(std::vector<T>& v) {
        for (size_t i = v.size(); i > 1; --i)
            std::swap(v[i - 1], v[size_t(below(i))]);
    }
    // An independent stream, so adding draws in one part of the composer does not shift another. The
    // child state goes through a second, different mixer: seeding splitmix with its own output xor a
    // constant gave visibly correlated streams for neighbouring seeds (201 and 202 drew the same room).
    Rng fork(uint64_t salt) { return Rng(fmix64(next() ^ fmix64(salt + 1))); }

  private:
    static uint64_t fmix64(uint64_t k) { // MurmurHash3 finaliser
        k ^= k >> 33;
        k *= 0xFF51AFD7ED558CCDull;
        k ^= k >> 33;
        k *= 0xC4CEB9FE1A85EC53ull;
        return k ^ (k >> 33);
    }
    uint64_t state_;
};

} // namespace sg::synth
