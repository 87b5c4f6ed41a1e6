// SavedCalls (src/engine/saved_calls.h), the one arena of every module's saved render calls:
// calls written over in place when they fit, a new record otherwise, and compaction that keeps
// exactly the records their owners still point at. Then the engine on top of it: saved calls
// that are replayed across compactions, undo (detached modules take theirs out of the arena)
// and retained drawings.
#include <gtest/gtest.h>

#include <map>

#include "engine/saved_calls.h"
#include "engine_test_support.h"

namespace deco::test {
namespace {

std::vector<double> values(std::span<const double> s) { return {s.begin(), s.end()}; }

TEST(SavedCalls, CallsThatFitAreWrittenOverInPlace) {
  SavedCalls store;
  SavedSpan a, b;
  store.put(a, 1, std::vector<double>{1, 2, 3});
  store.put(b, 2, std::vector<double>{4, 5});
  size_t size = store.size();
  uint64_t at = a.at;
  for (int pass = 0; pass < 10; ++pass) {  // a model redrawn as it was: nothing grows, nothing moves
    store.put(a, 1, std::vector<double>{7, 8, 9});
    store.put(b, 2, std::vector<double>{6});
  }
  EXPECT_EQ(store.size(), size);
  EXPECT_EQ(store.deadSize(), 0u);
  EXPECT_EQ(a.at, at);
  EXPECT_EQ(values(store.calls(a)), (std::vector<double>{7, 8, 9}));
  EXPECT_EQ(values(store.calls(b)), (std::vector<double>{6}));
}

TEST(SavedCalls, LongerCallsTakeANewRecordAndCompactionKeepsOnlyLiveOnes) {
  SavedCalls store;
  std::map<ModuleId, SavedSpan> spans;
  store.put(spans[1], 1, std::vector<double>{1, 1});
  store.put(spans[2], 2, std::vector<double>{2, 2, 2});
  store.put(spans[3], 3, std::vector<double>{3});
  store.put(spans[1], 1, std::vector<double>{1, 1, 1, 1, 1});  // does not fit: to the end
  EXPECT_EQ(store.deadSize(), SavedCalls::kHeader + 2);
  EXPECT_FALSE(store.wasteful());
  store.release(spans[3]);
  EXPECT_TRUE(spans[3].empty());
  EXPECT_TRUE(store.calls(spans[3]).empty());
  store.put(spans[2], 2, std::vector<double>{});  // nothing drawn: released
  EXPECT_TRUE(store.wasteful());

  SavedSpan stale = spans[1];
  spans.erase(1);  // its owner is gone: the record is dead though nobody released it
  SavedSpan other;
  store.put(other, 4, std::vector<double>{4, 4});
  store.compact([&](ModuleId id) -> SavedSpan* {
    if (id == 4) return &other;
    auto it = spans.find(id);
    return it == spans.end() ? nullptr : &it->second;
  });
  EXPECT_EQ(store.deadSize(), 0u);
  EXPECT_EQ(store.size(), SavedCalls::kHeader + 2);  // module 4's record alone
  EXPECT_EQ(values(store.calls(other)), (std::vector<double>{4, 4}));
  EXPECT_NE(other.at, stale.at);
  EXPECT_FALSE(store.wasteful());
}

TEST(SavedCalls, CompactionShrinksARecordToItsCalls) {
  SavedCalls store;
  SavedSpan a, b;
  store.put(a, 1, std::vector<double>{1, 2, 3, 4});
  store.put(a, 1, std::vector<double>{5});  // fits: the record keeps its room for 4
  store.put(b, 2, std::vector<double>{6, 6});
  store.compact([&](ModuleId id) { return id == 1 ? &a : &b; });
  EXPECT_EQ(store.size(), 2 * SavedCalls::kHeader + 1 + 2);
  EXPECT_EQ(values(store.calls(a)), (std::vector<double>{5}));
  EXPECT_EQ(values(store.calls(b)), (std::vector<double>{6, 6}));
  store.put(a, 1, std::vector<double>{7, 7});  // no longer fits: a new record
  EXPECT_EQ(values(store.calls(a)), (std::vector<double>{7, 7}));
  EXPECT_EQ(values(store.calls(b)), (std::vector<double>{6, 6}));
}

TEST(SavedCalls, RecordsStayWhereTheyAreWhileTheArenaGrows) {
  SavedCalls store;
  SavedSpan first;
  store.put(first, 1, std::vector<double>{1, 2, 3});
  const double* where = store.calls(first).data();
  std::vector<SavedSpan> others(4 * SavedCalls::kMaxChunk / 100);
  for (size_t i = 0; i < others.size(); ++i)  // several chunks' worth: the arena grows, nothing moves
    store.put(others[i], i + 2, std::vector<double>(98, double(i)));
  SavedSpan large;  // larger than any chunk: a chunk of its own
  std::vector<double> big(SavedCalls::kMaxChunk + 5, 7.0);
  store.put(large, 9, big);
  EXPECT_EQ(store.calls(first).data(), where);
  EXPECT_EQ(values(store.calls(first)), (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(values(store.calls(others.back())), std::vector<double>(98, double(others.size() - 1)));
  EXPECT_EQ(values(store.calls(large)), big);
  EXPECT_EQ(store.size(), (SavedCalls::kHeader + 3) + others.size() * (SavedCalls::kHeader + 98) +
                              (SavedCalls::kHeader + big.size()));

  for (size_t i = 0; i < others.size(); i += 2) store.release(others[i]);  // half of them dead
  store.release(large);
  ASSERT_TRUE(store.wasteful());
  store.compact([&](ModuleId id) -> SavedSpan* {
    if (id == 1) return &first;
    return id - 2 < others.size() ? &others[id - 2] : nullptr;
  });
  EXPECT_EQ(store.deadSize(), 0u);
  EXPECT_EQ(store.size(), SavedCalls::kHeader + 3 + (others.size() / 2) * (SavedCalls::kHeader + 98));
  EXPECT_EQ(values(store.calls(first)), (std::vector<double>{1, 2, 3}));
  for (size_t i = 1; i < others.size(); i += 2)
    ASSERT_EQ(values(store.calls(others[i])), std::vector<double>(98, double(i))) << i;
}

TEST(SavedCalls, ARecordWrittenInPiecesStaysWhileItFitsAndMovesWholeWhenItOutgrowsItsRoom) {
  SavedCalls store;
  SavedSpan a, b;
  store.put(a, 1, std::vector<double>{1, 2, 3, 4});
  store.put(b, 2, std::vector<double>{9});
  uint64_t at = a.at;
  store.open(a);  // a render of two pieces that fit the room of 4
  std::span<double> second = store.add(a, 1, std::vector<double>{5, 6});
  EXPECT_EQ(second.data(), store.calls(a).data());
  second = store.add(a, 1, std::vector<double>{7});
  EXPECT_EQ(second.data(), store.calls(a).data() + 2);
  EXPECT_EQ(a.at, at);
  EXPECT_EQ(values(store.calls(a)), (std::vector<double>{5, 6, 7}));
  EXPECT_EQ(store.deadSize(), 0u);

  store.open(a);
  store.add(a, 1, std::vector<double>{1, 1, 1});
  second = store.add(a, 1, std::vector<double>{2, 2});  // 5 > 4: the record moves with its first piece
  EXPECT_NE(a.at, at);
  EXPECT_EQ(values(store.calls(a)), (std::vector<double>{1, 1, 1, 2, 2}));
  EXPECT_EQ(values(second), (std::vector<double>{2, 2}));
  EXPECT_EQ(store.deadSize(), SavedCalls::kHeader + 4);
  EXPECT_EQ(values(store.calls(b)), (std::vector<double>{9}));
  store.compact([&](ModuleId id) { return id == 1 ? &a : &b; });  // the moved record is the live one
  EXPECT_EQ(values(store.calls(a)), (std::vector<double>{1, 1, 1, 2, 2}));
  EXPECT_EQ(store.size(), 2 * SavedCalls::kHeader + 5 + 1);
}

TEST(SavedCalls, TheLastRecordGrowsWhereItIsAsItsPiecesArrive) {
  SavedCalls store;
  SavedSpan a, c;
  store.put(a, 1, std::vector<double>{1});
  store.open(c);  // a new module's first render, in three pieces: its record is the last one
  store.add(c, 3, std::vector<double>{3});
  uint64_t at = c.at;
  store.add(c, 3, std::vector<double>{3, 3});
  store.add(c, 3, std::vector<double>(5, 4.0));
  EXPECT_EQ(c.at, at);
  EXPECT_EQ(store.deadSize(), 0u);
  EXPECT_EQ(store.size(), 2 * SavedCalls::kHeader + 1 + 8);
  EXPECT_EQ(values(store.calls(c)), (std::vector<double>{3, 3, 3, 4, 4, 4, 4, 4}));
  store.put(a, 1, std::vector<double>{1, 2});  // not the last one: it moves
  EXPECT_EQ(store.deadSize(), SavedCalls::kHeader + 1);
  EXPECT_EQ(values(store.calls(c)), (std::vector<double>{3, 3, 3, 4, 4, 4, 4, 4}));
  EXPECT_EQ(values(store.calls(a)), (std::vector<double>{1, 2}));
}

// A module that draws `lines` lines at its render while its render is on.
Behaviour drawsLines(const int& lines) {
  Behaviour b;
  b.draw = [&lines](RenderAPI& api) {
    for (int i = 0; i < lines; ++i) api.line({0, double(i), 0}, {1, double(i), 0});
    return kAgain;
  };
  return b;
}

class EngineSavedCalls : public EngineFixture {
 protected:
  // The lines of the last step's frame, as text.
  std::vector<std::string> lines() {
    std::vector<std::string> out;
    for (const std::string& s : decode(frame))
      if (s.rfind("line", 0) == 0 || s.rfind("begin", 0) == 0) out.push_back(s);
    return out;
  }
};

TEST_F(EngineSavedCalls, SavedCallsAreReplayedAcrossCompactionsAndUndo) {
  int growing = 1, fixed = 2;
  add("a", drawsLines(growing));
  ModuleId b = add("b", drawsLines(fixed)), c = add("c", drawsLines(fixed));
  step();
  engine.setModuleCall(b, k::Render, false);  // b is drawn from its saved calls from now on
  engine.setModuleCall(c, k::Render, false);
  fixed = 0;  // what they would draw if called
  for (growing = 2; growing < 12; ++growing) step();  // a outgrows its record every step: compactions
  std::vector<std::string> expected = {"begin 1"};
  for (int i = 0; i < 11; ++i) expected.push_back("line (0," + std::to_string(i) + ")-(1," + std::to_string(i) + ")");
  for (const char* m : {"begin 2", "line (0,0)-(1,0)", "line (0,1)-(1,1)", "begin 3", "line (0,0)-(1,0)",
                        "line (0,1)-(1,1)"})
    expected.push_back(m);
  EXPECT_EQ(lines(), expected);

  DetachedModules detached = engine.detachModules(std::vector<ModuleId>{b});
  for (; growing < 20; ++growing) step();  // compactions while b's calls are out of the engine
  engine.reattachModules(std::move(detached));
  growing = 1;
  step();
  EXPECT_EQ(lines(), (std::vector<std::string>{"begin 1", "line (0,0)-(1,0)", "begin 2", "line (0,0)-(1,0)",
                                               "line (0,1)-(1,1)", "begin 3", "line (0,0)-(1,0)",
                                               "line (0,1)-(1,1)"}));
}

TEST_F(EngineSavedCalls, ARetainedDrawingKeepsItsCallsWhenOthersMove) {
  engine.setParameter(k::IncrementalRender, 1);  // a removed module's drawing stays
  int one = 1, many = 1;
  ModuleId a = add("a", drawsLines(one)), b = add("b", drawsLines(many));
  step();
  engine.removeModule(a);
  for (many = 2; many < 10; ++many) {
    engine.setModuleCall(b, k::Render, true);  // incremental: b renders again only when asked
    step();
  }
  EXPECT_EQ(lines().front(), "begin 1");
  EXPECT_EQ(lines()[1], "line (0,0)-(1,0)");
  EXPECT_EQ(lines().size(), 2u + 1u + 9u);
}

// A Recorder that counts the lines it is drawn one by one (not those it takes as recorded calls).
class CountingRecorder : public Recorder {
 public:
  using Recorder::Recorder;
  void line(Vector3 a, Vector3 b) override {
    ++drawn;
    Recorder::line(a, b);
  }
  int drawn = 0;
};

TEST_F(EngineSavedCalls, AModuleDrawnFromItsSavedCallsIsCopiedIntoARecordingUndecoded) {
  int n = 3;
  ModuleId a = add("a", drawsLines(n));
  step();
  engine.setModuleCall(a, k::Render, false);  // drawn from its saved calls from now on
  CommandList again;
  CountingRecorder recorder(again);
  engine.step(recorder);
  EXPECT_EQ(recorder.drawn, 0);
  EXPECT_EQ(again.data, frame.data);  // the same frame as the render drew
}

// Renders each module of a run as the script runtime's command buffer does when a render spans
// flushes: a recorded piece (a line and a drawInstance naming its string table), a line drawn
// through the RenderAPI the engine gives the item (as a native does), a second recorded piece.
class PiecewiseBatcher : public ModuleBatcher {
 public:
  void produceBatch(Engine&, std::span<Module* const>, std::span<CallResult>, size_t&) override {}
  void renderBatch(std::span<Module* const> modules, std::span<const RenderCall>, RenderBatchSink& sink,
                   std::span<CallResult> results, size_t& called) override {
    for (size_t k = 0; k < modules.size(); ++k) {
      RenderAPI& api = sink.beginItem(k);
      std::vector<std::string> table = {"unused", "motif-" + std::to_string(k)};
      std::vector<double> first = {double(Op::Line), 0, 0, 0, 1, 0, 0, double(Op::DrawInstance), 1};
      sink.itemCalls(k, first, table);
      api.line({0, 1, 0}, {1, 1, 0});
      std::vector<double> second = {double(Op::Line), 0, 2, 0, 1, 2, 0};
      sink.itemCalls(k, second, {});
      results[k] = CallResult::DontCallAgain;
      sink.endItem(k, results[k]);
      called = k + 1;
    }
  }
};

class PiecewiseModule : public NativeModule {
 public:
  explicit PiecewiseModule(PiecewiseBatcher& batcher) : batcher_(&batcher) {}
  bool hasProduce() const override { return false; }
  std::string name() const override { return "piecewise"; }
  ModuleBatcher* batcher() override { return batcher_; }

 protected:
  CallResult draw(RenderAPI&, const RenderCall&) override { return CallResult::DontCallAgain; }

 private:
  PiecewiseBatcher* batcher_;
};

TEST_F(EngineSavedCalls, ARenderThatArrivesInPiecesIsSavedWholeInItsOrder) {
  PiecewiseBatcher batcher;
  for (int i = 0; i < 2; ++i) engine.addModule(std::make_unique<PiecewiseModule>(batcher));
  step();
  Log drawn = decode(frame);
  EXPECT_EQ(drawn, (Log{"begin 1", "line (0,0)-(1,0)", "drawInstance motif-0", "line (0,1)-(1,1)",
                        "line (0,2)-(1,2)", "end", "begin 2", "line (0,0)-(1,0)", "drawInstance motif-1",
                        "line (0,1)-(1,1)", "line (0,2)-(1,2)", "end"}));
  step();  // drawn from their saved calls (kDontCallAgain)
  EXPECT_EQ(decode(frame), drawn);
}

TEST_F(EngineSavedCalls, NoSavedCallsWhenSavingIsOff) {
  int n = 3;
  ModuleId a = add("a", drawsLines(n));
  step();
  engine.setModuleParameter(a, k::ModuleSaveRenderCalls, 0);
  engine.setModuleCall(a, k::Render, false);
  step();
  EXPECT_EQ(lines(), (std::vector<std::string>{"begin 1"}));  // nothing saved to replay
}

}  // namespace
}  // namespace deco::test
