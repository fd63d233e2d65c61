// ScratchPool: exclusive leases, objects reused after a lease ends, as many made as were in use at once.
#include "util/scratch_pool.h"

#include <catch2/catch.hpp>

#include <atomic>
#include <set>
#include <thread>
#include <vector>

TEST_CASE("scratch pool: a returned object is lent again instead of a new one", "[util]") {
    sg::ScratchPool<std::vector<int>> pool;
    const std::vector<int>* first = nullptr;
    {
        auto a = pool.lease();
        a->assign(10, 7);
        first = &*a;
    }
    auto b = pool.lease();
    CHECK(&*b == first);
    CHECK(b->size() == 10); // the same object, contents and all: callers reset what they need
    CHECK(pool.created() == 1);
}

TEST_CASE("scratch pool: leases held at once are distinct objects", "[util]") {
    std::atomic<int> made{0};
    sg::ScratchPool<int> pool([&] {
        ++made;
        return std::make_unique<int>(0);
    });
    {
        auto a = pool.lease(), b = pool.lease(), c = pool.lease();
        CHECK(std::set<int*>{&*a, &*b, &*c}.size() == 3);
    }
    CHECK(made.load() == 3);
    // Eight threads, each holding one lease at a time: never more objects than threads, no sharing.
    std::atomic<bool> shared{false};
    std::vector<std::thread> threads;
    for (int t = 0; t < 8; ++t)
        threads.emplace_back([&] {
            for (int i = 0; i < 2000; ++i) {
                auto l = pool.lease();
                if ((*l)++ != 0) shared = true; // someone else's lease on the same object
                --*l;
            }
        });
    for (auto& t : threads)
        t.join();
    CHECK_FALSE(shared.load());
    CHECK(made.load() <= 3 + 8);
}
