// Tests of deco::ChunkedPool (src/core/chunked_pool.h): objects at stable addresses in chunks,
// the place of a destroyed object reused by the next one made, a throwing constructor leaving
// the pool as it was.
#include "core/chunked_pool.h"

#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace deco {
namespace {

struct Counted {
  static inline int alive = 0;
  explicit Counted(std::string n, bool fail = false) : name(std::move(n)) {
    if (fail) throw std::runtime_error("refused");
    ++alive;
  }
  ~Counted() { --alive; }
  std::string name;
};

TEST(ChunkedPool, ObjectsKeepTheirAddressesAsTheChunksGrow) {
  ChunkedPool<Counted, 4> pool;
  std::vector<Counted*> made;
  for (int i = 0; i < 11; ++i) made.push_back(pool.make(std::to_string(i)));
  EXPECT_EQ(pool.size(), 11u);
  EXPECT_EQ(pool.capacity(), 12u);  // three chunks of four
  EXPECT_EQ(std::set<Counted*>(made.begin(), made.end()).size(), 11u);
  for (int i = 0; i < 11; ++i) EXPECT_EQ(made[i]->name, std::to_string(i));
  for (Counted* c : made) pool.destroy(c);
  EXPECT_EQ(Counted::alive, 0);
  EXPECT_EQ(pool.size(), 0u);
}

TEST(ChunkedPool, ReusesThePlacesOfDestroyedObjectsLastFreedFirst) {
  ChunkedPool<Counted, 4> pool;
  Counted* a = pool.make("a");
  Counted* b = pool.make("b");
  Counted* c = pool.make("c");
  pool.destroy(a);
  pool.destroy(c);
  EXPECT_EQ(Counted::alive, 1);
  Counted* d = pool.make("d");
  Counted* e = pool.make("e");
  EXPECT_EQ(d, c);
  EXPECT_EQ(e, a);
  EXPECT_EQ(d->name, "d");
  EXPECT_EQ(b->name, "b");
  EXPECT_EQ(pool.capacity(), 4u);  // no new chunk: the freed places served
  Counted* f = pool.make("f");
  Counted* g = pool.make("g");  // the first chunk is full now
  EXPECT_EQ(pool.capacity(), 8u);
  for (Counted* x : {b, d, e, f, g}) pool.destroy(x);
  EXPECT_EQ(Counted::alive, 0);
}

TEST(ChunkedPool, AConstructorThatThrowsGivesItsPlaceBack) {
  ChunkedPool<Counted, 4> pool;
  Counted* a = pool.make("a");
  EXPECT_THROW(pool.make("b", true), std::runtime_error);
  EXPECT_EQ(pool.size(), 1u);
  Counted* c = pool.make("c");
  EXPECT_EQ(c, a + 1);  // the place the failed one took
  pool.destroy(a);
  pool.destroy(c);
  EXPECT_EQ(Counted::alive, 0);
}

}  // namespace
}  // namespace deco
