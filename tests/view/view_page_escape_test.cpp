// The viewer page with every character that means something to HTML, to a <script> element or to
// JSON in its title, run label and note: the <title> element holds the title HTML-escaped (its
// text unescapes to the title, and holds no raw '<', '>', '"'), nothing ends the data's <script>
// element early, and the data parses back to the same strings.
#include <gtest/gtest.h>

#include <string>

#include "lesplan/lesplan.h"
#include "test_util.h"
#include "view/view_page.h"

namespace lesplan::view {
namespace {

using lesplan::testing::runCommand;
using lesplan::testing::TempDir;

/// Text between the first `open` after `from` and the next `close`.
std::string between(const std::string& page, const std::string& open, const std::string& close,
                    std::size_t from = 0) {
  const std::size_t a = page.find(open, from);
  if (a == std::string::npos) return "<missing " + open + ">";
  const std::size_t b = page.find(close, a + open.size());
  if (b == std::string::npos) return "<missing " + close + ">";
  return page.substr(a + open.size(), b - a - open.size());
}

/// HTML's five named character references, decoded.
std::string htmlUnescape(std::string s) {
  for (const auto& [entity, c] : {std::pair<std::string, std::string>{"&lt;", "<"},
                                  {"&gt;", ">"},
                                  {"&quot;", "\""},
                                  {"&#39;", "'"},
                                  {"&apos;", "'"},
                                  {"&amp;", "&"}}) {
    for (std::size_t p = s.find(entity); p != std::string::npos; p = s.find(entity, p + 1)) {
      s.replace(p, entity.size(), c);
    }
  }
  return s;
}

std::size_t occurrences(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

TEST(ViewPageEscaping, EverySpecialCharacterOfTitleLabelAndNoteSurvivesUnharmed) {
  TempDir dir("view-escape");
  const std::string out = (dir / "run").string();
  const auto plan = runCommand(std::string(LESPLAN_CLI_PATH) +
                               " plan --env potential-2d --iterations 300 --quiet --out " + out);
  ASSERT_EQ(plan.status, 0) << plan.output;
  const std::string viewerPage = viewPage({{out, "x", ""}});
  const std::size_t scripts = occurrences(viewerPage, "</script");
  for (const std::string special :
       {"<", ">", "&", "\"", "'", "&amp;", "</script>", "<!--", "-->", "</title>", "\\", "/", "\n",
        "\t", "\u2028", "\xc3\xa9", "@LESPLAN_DATA@", "@LESPLAN_TITLE@"}) {
    const std::string text = "a" + special + "b" + special;
    ViewPageOptions options;
    options.title = text;
    const std::string page = viewPage({{out, text, text}}, options);
    const std::string title = between(page, "<title>", "</title>");
    EXPECT_EQ(htmlUnescape(title), text) << "title " << special;
    EXPECT_EQ(title.find_first_of("<>\""), std::string::npos) << "title " << special;
    EXPECT_EQ(occurrences(page, "</script"), scripts) << special;
    EXPECT_EQ(occurrences(page, "<!--"), occurrences(viewerPage, "<!--")) << special;
    const nlohmann::json data = nlohmann::json::parse(
        between(page, "<script type=\"application/json\" id=\"lesplan-data\">", "</script>"));
    EXPECT_EQ(data.at("title"), text) << special;
    EXPECT_EQ(data.at("runs").at(0).at("label"), text) << special;
    EXPECT_EQ(data.at("runs").at(0).at("note"), text) << special;
  }
}

}  // namespace
}  // namespace lesplan::view
