// The web inspector's links (#query=10&step=3&dims=0,1): read as `fdit inspect`'s options,
// written back from a state, and refused with the key named when they are wrong.

#include <gtest/gtest.h>

#include "fdit/common/usage_error.h"
#include "fdit/viz/inspector/inspector_link.h"

namespace fdit::viz {
namespace {

TEST(InspectorLink, ReadsTheKeysAsTheInspectOptions) {
  const InspectOptions o = parseInspectorLink("#query=10&step=3&dims=0,1&zoom=query&layers=-tree");
  EXPECT_EQ(o.query, 10u);
  EXPECT_EQ(o.step, 3u);
  EXPECT_FALSE(o.batch);
  EXPECT_EQ(o.dims, "0,1");
  EXPECT_EQ(o.zoom, "query");
  EXPECT_EQ(o.layers, "-tree");
  EXPECT_EQ(parseInspectorLink("batch=4&pick=most-steps").batch, 4u);
  EXPECT_EQ(parseInspectorLink("batch=4&pick=most-steps").pick, "most-steps");
  // A browser may escape the comma.
  EXPECT_EQ(parseInspectorLink("dims=2%2C5").dims, "2,5");
  const InspectOptions none = parseInspectorLink("");
  EXPECT_FALSE(none.query || none.step || none.batch);
}

TEST(InspectorLink, RefusesWhatIsNotALinkNamingTheKey) {
  auto message = [](const std::string& link) {
    try {
      parseInspectorLink(link);
    } catch (const UsageError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message("query=ten").find("#query"), std::string::npos) << message("query=ten");
  EXPECT_NE(message("query=-1").find("#query"), std::string::npos);
  EXPECT_NE(message("step=1e3").find("#step"), std::string::npos);
  EXPECT_NE(message("speed=3").find("not a key"), std::string::npos);
  EXPECT_NE(message("query=1&query=2").find("twice"), std::string::npos);
  EXPECT_NE(message("query").find("key=value"), std::string::npos);
}

TEST(InspectorLink, WritesTheStateAndReadsItBack) {
  InspectorState s;
  EXPECT_EQ(inspectorLink(s), "");  // the end of the run
  s.moment = Moment::afterBatch(2);
  EXPECT_EQ(inspectorLink(s), "batch=2");
  s.moment = Moment::atQuery(120, 3);
  s.dims = std::make_pair<std::size_t, std::size_t>(0, 2);
  EXPECT_EQ(inspectorLink(s), "query=120&step=3&dims=0,2");
  s.zoom = Zoom::kSteps;
  s.layers.tree = !s.layers.tree;
  const std::string link = inspectorLink(s);
  EXPECT_EQ(link, std::string("query=120&step=3&dims=0,2&zoom=steps&layers=") +
                      (s.layers.tree ? "+" : "-") + "tree");
  const InspectOptions o = parseInspectorLink(link);
  EXPECT_EQ(o.query, 120u);
  EXPECT_EQ(o.step, 3u);
  EXPECT_EQ(o.dims, "0,2");
  EXPECT_EQ(o.zoom, "steps");
  // A window the pointer dragged to is not a zoom a link can name.
  s.window = PlaneBox{{0, 0}, {1, 1}};
  EXPECT_EQ(inspectorLink(s).find("zoom="), std::string::npos);
}

}  // namespace
}  // namespace fdit::viz
