// Tests of the render-call encoding (src/render/command_list.h) and of SceneRecorder
// (src/render/scene.h): the Recorder's layout of every opcode, replay round trips, commandLength,
// CommandList::append re-indexing string operands, malformed streams raising CommandStreamError,
// and SceneRecorder moving instance definitions (paper Section 7.2) into the scene's library; Tee
// (src/render/tee.h) forwarding every call to both sides; a large recording growing without a
// second copy of it resident.
#include "render/command_list.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "core/resident_memory.h"

#include "render/scene.h"
#include "render/tee.h"

namespace deco {
namespace {

Frame sampleFrame() {
  Frame f;
  f.right = {1, 2, 3};
  f.heading = {4, 5, 6};
  f.up = {7, 8, 9};
  f.position = {10, 11, 12};
  return f;
}

// One call of every RenderAPI method, all operands distinct, so that a swapped or dropped
// operand shows.
void drawEveryCall(RenderAPI& api) {
  api.line({1, 2, 3}, {4, 5, 6});
  api.circle({7, 8, 9}, 0.5);
  api.point({-1, -2, -3});
  const Vector3 triangle[] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  api.polygon(triangle);
  api.arc(2, 90);
  api.bezier({1, 1, 1}, {2, 2, 2}, {3, 3, 3}, {4, 4, 4}, 0.25, 0.75);
  api.multMatrix(sampleFrame());
  api.translate({0.1, 0.2, 0.3});
  api.loadIdentity();
  api.pushMatrix();
  api.popMatrix();
  api.color(ColorKind::Stroke, {0.1, 0.2, 0.3, 0.4});
  api.color(ColorKind::Fill, {0.5, 0.6, 0.7, 0.8});
  api.lineWidth(3);
  api.setParameter(303, 42);
  api.beginInstance("leaf");
  api.endInstance();
  api.drawInstance("stem");
  api.beginModule(7);
  api.endModule();
  api.image(5);
}

// What drawEveryCall records, as documented beside Op.
const std::vector<double> kEveryCall = {
    1,  1, 2, 3, 4, 5, 6,                                      // Line
    2,  7, 8, 9, 0.5,                                          // Circle
    3,  -1, -2, -3,                                            // Point
    4,  3, 0, 0, 0, 1, 0, 0, 0, 1, 0,                          // Polygon
    5,  2, 90,                                                 // Arc
    6,  1, 1, 1, 2, 2, 2, 3, 3, 3, 4, 4, 4, 0.25, 0.75,        // Bezier
    7,  1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12,                 // MultMatrix
    19, 0.1, 0.2, 0.3,                                         // Translate
    8,                                                         // LoadIdentity
    9,                                                         // PushMatrix
    10,                                                        // PopMatrix
    11, 0, 0.1, 0.2, 0.3, 0.4,                                 // Color stroke
    11, 1, 0.5, 0.6, 0.7, 0.8,                                 // Color fill
    12, 3,                                                     // LineWidth
    13, 303, 42,                                               // SetParameter
    14, 0,                                                     // BeginInstance "leaf"
    15,                                                        // EndInstance
    16, 1,                                                     // DrawInstance "stem"
    17, 7,                                                     // BeginModule
    18,                                                        // EndModule
    21, 5,                                                     // Image
};
constexpr size_t kEveryCallCommands = 21;  // the calls of drawEveryCall

CommandList recordEveryCall() {
  CommandList list;
  Recorder recorder(list);
  drawEveryCall(recorder);
  return list;
}

// What InstanceNames records into, a base of its own so that it is constructed before the
// Recorder that reads it (a member would be constructed after).
struct InstanceSink {
  CommandList sink;
};

// The instance ids a stream names, in order (BeginInstance and DrawInstance alike).
class InstanceNames : private InstanceSink, public Recorder {
 public:
  InstanceNames() : Recorder(sink) {}
  std::vector<std::string> names;
  void beginInstance(const std::string& id) override { names.push_back("begin " + id); }
  void drawInstance(const std::string& id) override { names.push_back("draw " + id); }
};

std::vector<std::string> instanceNames(const CommandList& list) {
  InstanceNames api;
  replay(list, api);
  return api.names;
}

void expectMalformed(std::vector<double> data, std::vector<std::string> strings = {}) {
  CommandList sink;
  Recorder api(sink);
  EXPECT_THROW(replay(data, strings, api), CommandStreamError) << "stream of " << data.size() << " values";
}

TEST(CommandList, RecorderWritesTheDocumentedLayoutForEveryOpcode) {
  CommandList list = recordEveryCall();
  EXPECT_EQ(list.data, kEveryCall);
  EXPECT_EQ(list.strings, (std::vector<std::string>{"leaf", "stem"}));
}

TEST(CommandList, ReplayRoundTripsEveryOpcode) {
  CommandList original = recordEveryCall();
  CommandList copy;
  Recorder recorder(copy);
  replay(original, recorder);
  EXPECT_EQ(copy.data, original.data);
  EXPECT_EQ(copy.strings, original.strings);
}

TEST(CommandList, ReplayedTransformsReachTheSameState) {
  CommandList list;
  Recorder first(list);
  first.multMatrix(Frame::rotation(30, {0, 0, 1}));
  first.translate({1, 2, 0});
  first.pushMatrix();
  first.multMatrix(Frame::scaling({2, 2, 2}));
  CommandList ignored;
  Recorder second(ignored);
  replay(list, second);
  EXPECT_EQ(second.currentFrame(), first.currentFrame());
  second.popMatrix();
  first.popMatrix();
  EXPECT_EQ(second.currentFrame(), first.currentFrame());
}

TEST(CommandList, CommandLengthStepsThroughEveryOpcode) {
  size_t commands = 0, at = 0;
  for (; at < kEveryCall.size(); at += commandLength(kEveryCall, at)) ++commands;
  EXPECT_EQ(at, kEveryCall.size());
  EXPECT_EQ(commands, kEveryCallCommands);
}

// The planar forms replay as the long forms, with the same doubles down to the sign of zero: a
// Recorder fed by the replay of Line2D and MultMatrix2D records what Line and MultMatrix with
// +0 z parts (up (0, 0, 1)) are.
TEST(CommandList, ThePlanarFormsReplayAsTheLongFormsWithTheSameDoubles) {
  const std::vector<double> planar = {25, 1, -2, -0.0, 4,              // Line2D
                                      26, 0.5, -0.0, 2, 3, -4, 5};     // MultMatrix2D
  const std::vector<double> expected = {1, 1, -2, 0, -0.0, 4, 0,                 // Line
                                        7, 0.5, -0.0, 0, 2, 3, 0, 0, 0, 1, -4, 5, 0};  // MultMatrix
  EXPECT_EQ(commandLength(planar, 0), 5u);
  EXPECT_EQ(commandLength(planar, 5), 7u);
  CommandList copy;
  Recorder recorder(copy);
  replay(planar, {}, recorder);
  ASSERT_EQ(copy.data.size(), expected.size());
  for (size_t i = 0; i < expected.size(); ++i)
    EXPECT_EQ(std::signbit(copy.data[i]), std::signbit(expected[i])) << "double " << i;
  EXPECT_EQ(copy.data, expected);
  EXPECT_EQ(longForm(Op::Line2D), Op::Line);
  EXPECT_EQ(longForm(Op::MultMatrix2D), Op::MultMatrix);
  expectMalformed({25, 1, -2, 0});           // Line2D cut short
  expectMalformed({26, 0.5, 0, 2, 3, -4});   // MultMatrix2D cut short
}

TEST(CommandList, AppendReindexesTheStringsOfTheAppendedList) {
  CommandList a, b;
  Recorder ra(a), rb(b);
  ra.beginInstance("a1");
  ra.endInstance();
  ra.drawInstance("a2");
  // A polygon whose operands look like string opcodes (14, 16) must be skipped whole.
  const Vector3 tricky[] = {{14, 0, 16}, {16, 1, 14}};
  rb.polygon(tricky);
  rb.drawInstance("b1");
  rb.beginInstance("b2");
  rb.endInstance();
  CommandList polygonPart;
  Recorder(polygonPart).polygon(tricky);

  a.append(b);
  EXPECT_EQ(a.strings, (std::vector<std::string>{"a1", "a2", "b1", "b2"}));
  EXPECT_EQ(instanceNames(a), (std::vector<std::string>{"begin a1", "draw a2", "draw b1", "begin b2"}));
  // The polygon's operands are untouched.
  size_t polygonAt = 2 + 1 + 2;  // BeginInstance, EndInstance, DrawInstance
  EXPECT_EQ(std::vector<double>(a.data.begin() + polygonAt, a.data.begin() + polygonAt + polygonPart.data.size()),
            polygonPart.data);
}

TEST(CommandList, AppendWithoutStringsCopiesTheCalls) {
  CommandList a, b;
  Recorder(a).drawInstance("x");
  Recorder(b).line({1, 2, 3}, {4, 5, 6});
  std::vector<double> expected(a.data.begin(), a.data.end());
  expected.insert(expected.end(), b.data.begin(), b.data.end());
  a.append(b);
  EXPECT_EQ(a.data, expected);
  EXPECT_EQ(a.strings, (std::vector<std::string>{"x"}));
}

TEST(CommandList, AppendToAnEmptyListEqualsTheAppendedList) {
  CommandList empty, every = recordEveryCall();
  empty.append(every);
  EXPECT_EQ(empty.data, every.data);
  EXPECT_EQ(empty.strings, every.strings);
}

TEST(CommandList, AppendCallsTakesOnlyTheStringsItsCallsName) {
  CommandList source, target;
  Recorder r(source);
  r.drawInstance("unused");  // in the table, but not among the appended calls
  size_t from = source.data.size();
  r.point({1, 2, 3});
  r.drawInstance("used");
  target.appendCalls(std::span<const double>(source.data).subspan(from), source.strings, source.meshes);
  EXPECT_EQ(target.strings, (std::vector<std::string>{"used"}));
  EXPECT_EQ(instanceNames(target), (std::vector<std::string>{"draw used"}));
}

TEST(CommandList, AppendCallsRejectsAMissingString) {
  CommandList target;
  const double drawSixth[] = {static_cast<double>(Op::DrawInstance), 5};
  const std::string table[] = {"only"};
  EXPECT_THROW(target.appendCalls(drawSixth, table, {}), CommandStreamError);
}

TEST(CommandList, RecorderWorksOutItsTransformFromAppendedCalls) {
  CommandList source, target;
  Recorder(source).multMatrix(Frame::translation({3, 4, 0}));
  Recorder recorder(target);
  EXPECT_TRUE(recorder.appendCalls(source.data, source.strings, source.meshes));
  EXPECT_EQ(recorder.currentFrame().position, (Vector3{3, 4, 0}));
  EXPECT_EQ(target.data, source.data);
}

// This process's peak resident memory in bytes (VmHWM), nullopt when /proc does not say.
std::optional<size_t> peakResidentBytes() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmHWM:", 0) == 0) return std::stoull(line.substr(6)) * 1024;
  return std::nullopt;
}

TEST(CommandList, ALargeRecordingGrowsWithoutASecondCopyResident) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "the sanitizer's realloc copies";
#endif
  // Resets the peak to what is resident now (proc(5), clear_refs).
  if (!(std::ofstream("/proc/self/clear_refs") << "5")) GTEST_SKIP() << "no /proc/self/clear_refs";
  std::optional<size_t> before = residentMemoryBytes(0);
  ASSERT_TRUE(before);
  CommandList frame;
  Recorder recorder(frame);
  while (frame.data.size() < (size_t{8} << 20)) recorder.line({1, 2, 3}, {4, 5, 6});  // 64 MB
  for (size_t capacity = frame.data.capacity(); frame.data.capacity() == capacity;) recorder.line({1, 2, 3}, {4, 5, 6});
  // It has just grown past 64 MB of touched pages: a copy into a new block would have made the
  // peak twice what is resident now.
  std::optional<size_t> peak = peakResidentBytes(), now = residentMemoryBytes(0);
  ASSERT_TRUE(peak && now);
  EXPECT_LT(*peak - *before, (*now - *before) * 5 / 4);
  EXPECT_EQ(frame.data[frame.data.size() - 1], 6);
}

TEST(CommandList, ReplayRejectsUnknownOpcodes) {
  for (double op : {0.0, -1.0, 20.0, 99.0}) expectMalformed({op});
  expectMalformed({9, 42});  // a valid command, then garbage
}

TEST(CommandList, AMalformedStreamIsAStdExceptionSayingWhy) {
  CommandList sink;
  Recorder api(sink);
  try {
    replay(std::vector<double>{99}, {}, api);
    ADD_FAILURE() << "accepted";
  } catch (const std::exception& e) {  // what every host catches
    EXPECT_EQ(std::string(e.what()).rfind("render command stream has unknown opcode 99", 0), 0u) << e.what();
  }
}

TEST(CommandList, ReplayRejectsEveryTruncatedCommand) {
  CommandList every = recordEveryCall();
  for (size_t at = 0; at < every.data.size(); at += commandLength(every.data, at)) {
    size_t length = commandLength(every.data, at);
    if (length == 1) continue;  // no operands to cut
    SCOPED_TRACE("opcode " + std::to_string(every.data[at]));
    std::vector<double> cut(every.data.begin(), every.data.begin() + static_cast<long>(at + length - 1));
    expectMalformed(cut, every.strings);
  }
}

TEST(CommandList, ReplayRejectsABadPolygonCount) {
  expectMalformed({4, -1});
  expectMalformed({4, 1.5, 0, 0, 0, 0, 0, 0});
  expectMalformed({4, 2, 0, 0, 0});  // more points than values
  expectMalformed({4, std::nan("")});
  expectMalformed({4, 1e300, 0, 0, 0});
}

TEST(CommandList, ReplayRejectsAMissingString) {
  expectMalformed({16, 0});
  expectMalformed({14, 1}, {"only"});
  expectMalformed({16, -1}, {"only"});
}

TEST(CommandList, ReplayRejectsABadImageId) {
  for (double id : {-1.0, 0.5, std::nan(""), 4294967296.0}) expectMalformed({21, id});
  CommandList sink;
  Recorder api(sink);
  replay(std::vector<double>{21, 4294967295.0}, {}, api);  // the largest id is well-formed
  EXPECT_EQ(sink.data, (std::vector<double>{21, 4294967295.0}));
}

TEST(CommandList, ReplayOfAnEmptyStreamDoesNothing) {
  CommandList sink;
  Recorder api(sink);
  replay(CommandList{}, api);
  EXPECT_TRUE(sink.empty());
}

// --- SceneRecorder ---

// The opcodes of a stream, in order.
std::vector<int> opcodes(const CommandList& list) {
  std::vector<int> ops;
  for (size_t at = 0; at < list.data.size(); at += commandLength(list.data, at))
    ops.push_back(static_cast<int>(list.data[at]));
  return ops;
}

constexpr int kLine = 1, kCircle = 2, kPoint = 3, kColor = 11, kLineWidth = 12, kDrawInstance = 16,
              kMult = 7;

// The style prelude of every definition: stroke colour, fill colour, line width.
const std::vector<int> kStylePrelude{kColor, kColor, kLineWidth};

std::vector<int> withStylePrelude(std::vector<int> ops) {
  ops.insert(ops.begin(), kStylePrelude.begin(), kStylePrelude.end());
  return ops;
}

class SceneRecorderTest : public ::testing::Test {
 protected:
  // Draws a point, defines "leaf" as a line and a circle, then draws another point.
  void drawWithLeaf() {
    recorder.point({0, 0, 0});
    recorder.beginInstance("leaf");
    recorder.line({0, 0, 0}, {0, 1, 0});
    recorder.circle({0, 1, 0}, 0.5);
    recorder.endInstance();
    recorder.point({1, 0, 0});
  }

  Scene scene;
  SceneRecorder recorder{scene};
};

TEST_F(SceneRecorderTest, MovesTheDefinitionIntoTheLibraryAndLeavesDrawInstance) {
  drawWithLeaf();
  EXPECT_EQ(opcodes(scene.frame), (std::vector<int>{kPoint, kDrawInstance, kPoint}));
  EXPECT_EQ(instanceNames(scene.frame), (std::vector<std::string>{"draw leaf"}));
  ASSERT_EQ(scene.instances.count("leaf"), 1u);
  EXPECT_EQ(opcodes(scene.instances["leaf"]), withStylePrelude({kLine, kCircle}));
  EXPECT_TRUE(recorder.instanceExists("leaf"));
  EXPECT_FALSE(recorder.instanceExists("stem"));
}

TEST_F(SceneRecorderTest, DefinitionStartsWithTheCurrentStyle) {
  recorder.color(ColorKind::Stroke, {1, 0, 0, 1});
  recorder.color(ColorKind::Fill, {0, 0.5, 0, 0.25});
  recorder.lineWidth(4);
  drawWithLeaf();
  const std::vector<double> expected{kColor, 0, 1, 0, 0,   1,     // stroke
                                     kColor, 1, 0, 0.5, 0, 0.25,  // fill
                                     kLineWidth, 4};
  const CommandList& leaf = scene.instances["leaf"];
  ASSERT_GE(leaf.data.size(), expected.size());
  EXPECT_EQ(std::vector<double>(leaf.data.begin(), leaf.data.begin() + static_cast<long>(expected.size())), expected);
}

TEST_F(SceneRecorderTest, DefinitionWithTheDefaultStyleStartsWithTheDefaults) {
  drawWithLeaf();
  Style defaults;
  const std::vector<double> expected{kColor, 0, defaults.stroke.r, defaults.stroke.g, defaults.stroke.b, defaults.stroke.a,
                                     kColor, 1, defaults.fill.r,   defaults.fill.g,   defaults.fill.b,   defaults.fill.a,
                                     kLineWidth, defaults.lineWidth};
  const CommandList& leaf = scene.instances["leaf"];
  EXPECT_EQ(std::vector<double>(leaf.data.begin(), leaf.data.begin() + static_cast<long>(expected.size())), expected);
}

TEST_F(SceneRecorderTest, DefinitionIsLocalAndLeavesTheCallersStateAlone) {
  Frame placed = Frame::translation({5, 0, 0});
  recorder.multMatrix(placed);
  recorder.lineWidth(2);
  Style before = recorder.state().style();
  recorder.beginInstance("leaf");
  EXPECT_EQ(recorder.currentFrame(), Frame::identity());  // defined in its own coordinates
  recorder.multMatrix(Frame::rotation(90, {0, 0, 1}));
  recorder.color(ColorKind::Stroke, {0, 0, 1, 1});
  recorder.lineWidth(9);
  recorder.endInstance();
  EXPECT_EQ(recorder.currentFrame(), placed);
  EXPECT_EQ(recorder.state().style(), before);
  EXPECT_EQ(opcodes(scene.frame), (std::vector<int>{kMult, kLineWidth, kDrawInstance}));
}

TEST_F(SceneRecorderTest, BeginFrameClearsTheFrameAndKeepsTheLibrary) {
  drawWithLeaf();
  CommandList leaf = scene.instances["leaf"];
  recorder.beginFrame();
  EXPECT_TRUE(scene.frame.empty());
  EXPECT_TRUE(recorder.instanceExists("leaf"));
  EXPECT_EQ(scene.instances["leaf"].data, leaf.data);
  recorder.drawInstance("leaf");
  EXPECT_EQ(instanceNames(scene.frame), (std::vector<std::string>{"draw leaf"}));
}

TEST_F(SceneRecorderTest, RedefiningAnInstanceReplacesItsDefinition) {
  drawWithLeaf();
  recorder.beginInstance("leaf");
  recorder.point({0, 0, 0});
  recorder.endInstance();
  EXPECT_EQ(opcodes(scene.instances["leaf"]), withStylePrelude({kPoint}));
}

TEST_F(SceneRecorderTest, NestedDefinitionBecomesItsOwnEntryDrawnFromTheOuter) {
  recorder.beginInstance("flower");
  recorder.circle({0, 0, 0}, 1);
  recorder.beginInstance("petal");
  recorder.line({0, 0, 0}, {0, 1, 0});
  recorder.endInstance();
  recorder.point({0, 0, 0});
  recorder.endInstance();
  EXPECT_EQ(opcodes(scene.frame), (std::vector<int>{kDrawInstance}));
  EXPECT_EQ(instanceNames(scene.frame), (std::vector<std::string>{"draw flower"}));
  EXPECT_EQ(opcodes(scene.instances["flower"]), withStylePrelude({kCircle, kDrawInstance, kPoint}));
  EXPECT_EQ(instanceNames(scene.instances["flower"]), (std::vector<std::string>{"draw petal"}));
  EXPECT_EQ(opcodes(scene.instances["petal"]), withStylePrelude({kLine}));
}

TEST_F(SceneRecorderTest, ReplayingARecordedDefinitionRebuildsTheSameScene) {
  CommandList calls;
  Recorder plain(calls);
  plain.beginInstance("leaf");
  plain.line({0, 0, 0}, {0, 1, 0});
  plain.endInstance();
  replay(calls, recorder);
  Scene first = scene;
  recorder.beginFrame();
  replay(calls, recorder);
  EXPECT_EQ(scene.frame.data, first.frame.data);
  EXPECT_EQ(scene.frame.strings, first.frame.strings);
  EXPECT_EQ(scene.instances["leaf"].data, first.instances["leaf"].data);
}

TEST_F(SceneRecorderTest, TakesRecordedCallsAsTheyAre) {
  CommandList calls;
  Recorder(calls).line({0, 0, 0}, {0, 1, 0});
  EXPECT_TRUE(recorder.appendCalls(calls.data, calls.strings, calls.meshes));
  EXPECT_EQ(scene.frame.data, calls.data);
}

TEST_F(SceneRecorderTest, TakesRecordedCallsIntoTheDefinitionBeingMade) {
  CommandList calls, ending;
  Recorder(calls).line({0, 0, 0}, {0, 1, 0});
  Recorder(ending).endInstance();
  recorder.beginInstance("leaf");
  EXPECT_TRUE(recorder.appendCalls(calls.data, calls.strings, calls.meshes));
  EXPECT_FALSE(recorder.appendCalls(ending.data, ending.strings, ending.meshes));  // it closes the definition: replayed
  recorder.endInstance();
  EXPECT_EQ(opcodes(scene.frame), (std::vector<int>{kDrawInstance}));
  CommandList expected;
  Recorder e(expected);
  e.color(ColorKind::Stroke, Style{}.stroke);
  e.color(ColorKind::Fill, Style{}.fill);
  e.lineWidth(Style{}.lineWidth);
  e.line({0, 0, 0}, {0, 1, 0});
  EXPECT_EQ(scene.instances["leaf"].data, expected.data);
}

TEST_F(SceneRecorderTest, ReplaysRecordedCallsThatDefineAnInstance) {
  CommandList calls;
  Recorder r(calls);
  r.beginInstance("leaf");
  r.line({0, 0, 0}, {0, 1, 0});
  r.endInstance();
  EXPECT_FALSE(recorder.appendCalls(calls.data, calls.strings, calls.meshes));  // the caller replays them
  replay(calls, recorder);
  EXPECT_EQ(scene.instances.count("leaf"), 1u);
  EXPECT_EQ(opcodes(scene.frame), (std::vector<int>{kDrawInstance}));
}

TEST_F(SceneRecorderTest, KeepsImageCallsInTheFrameAndInDefinitions) {
  recorder.image(3);
  recorder.beginInstance("tile");
  recorder.image(4);
  recorder.endInstance();
  CommandList calls;
  Recorder(calls).image(5);
  EXPECT_TRUE(recorder.appendCalls(calls.data, calls.strings, calls.meshes));
  EXPECT_EQ(scene.frame.data, (std::vector<double>{21, 3, 16, 0, 21, 5}));
  std::span<const double> tile = scene.instances["tile"].data;
  ASSERT_GE(tile.size(), 2u);
  EXPECT_EQ(std::vector<double>(tile.end() - 2, tile.end()), (std::vector<double>{21, 4}));
}

// The engine draws a module through a Tee into the frame and into its saved calls: a call the Tee
// dropped (meshes, lights and materials once were) vanished from both.
TEST(Tee, EveryCallReachesBothSides) {
  auto draw = [](RenderAPI& api) {
    drawEveryCall(api);
    std::vector<Vector3> positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, normals(3, Vector3{0, 0, 1});
    std::vector<uint32_t> triangles = {0, 1, 2};
    api.mesh({positions, normals, triangles});
    api.light(1, Light{.position = {1, 0, 0, 0}});
    Material gold;
    gold.diffuse = {0.9, 0.7, 0.2, 1};
    api.material(MaterialFace::Front, gold);
    api.material(MaterialFace::Back, std::nullopt);
  };
  CommandList direct, first, second;
  Recorder r(direct), a(first), b(second);
  draw(r);
  Tee tee(a, b);
  draw(tee);
  EXPECT_EQ(first.data, direct.data);
  EXPECT_EQ(second.data, direct.data);
  EXPECT_EQ(second.strings, direct.strings);
}

}  // namespace
}  // namespace deco
