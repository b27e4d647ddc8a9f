// The one CSV reader and writer (io/csv.hpp) and the readers built on it: quoting, empty
// fields, blank lines, CRLF, an unterminated quote and a bad number named by file and line.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>

#include "io/csv.hpp"
#include "io/measured_load_reader.hpp"
#include "motion/measured_input.hpp"
#include "report/result_tables.hpp"
#include "study/text_table.hpp"

using namespace girdle;

namespace {

using Fields = std::vector<std::string>;

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  ADD_FAILURE() << "no exception";
  return {};
}

}  // namespace

TEST(Csv, ReadsQuotedFieldsAndTheirLines) {
  const auto r = readCsvRecords("name,note\n\"a,b\",\"say \"\"hi\"\"\"\n\"two\nlines\",x\nlast,1", "t.csv");
  ASSERT_EQ(r.size(), 4u);
  EXPECT_EQ(r[0].fields, (Fields{"name", "note"}));
  EXPECT_EQ(r[1].fields, (Fields{"a,b", "say \"hi\""}));
  EXPECT_EQ(r[2].fields, (Fields{"two\nlines", "x"}));
  EXPECT_EQ(r[3].fields, (Fields{"last", "1"}));  // no final line end
  EXPECT_EQ(r[1].line, 2);
  EXPECT_EQ(r[2].line, 3);
  EXPECT_EQ(r[3].line, 5);  // after the record of two lines
}

TEST(Csv, KeepsEmptyFieldsAndReportsBlankLines) {
  const auto r = readCsvRecords("a,,b,\r\n\r\n  \n,\n", "t.csv");
  ASSERT_EQ(r.size(), 4u);
  EXPECT_EQ(r[0].fields, (Fields{"a", "", "b", ""}));  // CRLF: no CR in the last field
  EXPECT_TRUE(r[1].blank());
  EXPECT_TRUE(r[2].blank());
  EXPECT_FALSE(r[3].blank());
  EXPECT_EQ(r[3].fields, (Fields{"", ""}));
  EXPECT_EQ(r[3].line, 4);
  EXPECT_TRUE(readCsvRecords("", "t.csv").empty());
}

TEST(Csv, OtherSeparators) {
  const auto r = readCsvRecords("time;x\n0;1,5\n", "t.csv", ';');
  EXPECT_EQ(r[1].fields, (Fields{"0", "1,5"}));
}

TEST(Csv, UnterminatedQuoteNamesTheLineItStarts) {
  EXPECT_EQ(messageOf([] { readCsvRecords("a,b\n1,\"2\n3,4\n", "t.csv"); }), "t.csv line 2: unterminated quoted field");
}

TEST(Csv, WriterQuotesOnlyWhereItMust) {
  CsvWriter csv(significantDigits(10));
  csv.record({"time", "a,b", "say \"hi\"", "cr\rlf\n"});
  csv.field(1.0 / 3.0).field(-0.0).field(std::numeric_limits<double>::quiet_NaN()).field("").endRecord();
  EXPECT_EQ(csv.text(), "time,\"a,b\",\"say \"\"hi\"\"\",\"cr\rlf\n\"\n0.3333333333,-0,nan,\n");
  const auto back = readCsvRecords(csv.text(), "t.csv");
  EXPECT_EQ(back[0].fields, (Fields{"time", "a,b", "say \"hi\"", "cr\rlf\n"}));  // a quoted CR is kept
  EXPECT_EQ(back[1].fields, (Fields{"0.3333333333", "-0", "nan", ""}));
  EXPECT_EQ(CsvWriter().field(0.1).text(), "0.1");  // shortest by default
}

TEST(Csv, StudyTableNamesTheRowWithTheWrongFieldCount) {
  EXPECT_EQ(messageOf([] { study::parseCsv("a,b\n1,2\n\"x\ny\",2,3\n", "s.csv"); }),
            "s.csv line 3: 3 fields, the header has 2");
  EXPECT_EQ(messageOf([] { study::parseCsv("a,b\n\"1,2\n", "s.csv"); }), "s.csv line 2: unterminated quoted field");
}

TEST(Csv, ResultTableNamesTheLineAndColumnOfABadNumber) {
  const auto file = std::filesystem::temp_directory_path() / "girdle_test_csv_result.csv";
  std::ofstream(file) << "time,DLTa\r\n0,nan\r\n\r\n0.1,0.5\r\n0.2,1,5\n";
  const std::string path = file.string();
  EXPECT_EQ(messageOf([&] { report::readResultTable(path); }), path + " line 5: 3 fields, the header has 2");
  std::ofstream(file) << "time,DLTa\n0,0.5\n\n0.1,abc\n";
  EXPECT_EQ(messageOf([&] { report::readResultTable(path); }), path + " line 4, column 'DLTa': 'abc' is not a number");
  std::ofstream(file) << "time,DLTa\r\n0,nan\r\n\r\n0.1,-inf\r\n";
  const report::ResultTable t = report::readResultTable(path);
  EXPECT_EQ(t.labels, (Fields{"DLTa"}));
  EXPECT_EQ(t.time, (std::vector<double>{0.0, 0.1}));
  EXPECT_TRUE(std::isnan(t.columns[0][0]));
  EXPECT_EQ(t.columns[0][1], -std::numeric_limits<double>::infinity());
  std::filesystem::remove(file);
}

TEST(Csv, MeasuredLoadNamesTheLineOfABadNumber) {
  EXPECT_EQ(messageOf([] { parseMeasuredLoad("time, Fx ,Fy,Fz\n\n0,1,2,3\n0.1, 0x1p3 ,2,3\n", "m.csv"); }),
            "m.csv line 4, column 'Fx': '0x1p3' is not a number");
  const MeasuredLoad m = parseMeasuredLoad("time,F\r\n0, 10 \r\n\r\n1,12\r\n", "m.csv");
  EXPECT_EQ(m.F_N, (std::vector<double>{10.0, 12.0}));
}

TEST(Csv, LabAngleTableUnquotesLabelsAndNamesTheLineOfABadValue) {
  const motion::SampledTable t =
      motion::readAngleText("# exported\n\"Time\";\"elev deg\";\n0;10;\n\n0,1;abc\n0.2;30\n", "a.csv");
  EXPECT_EQ(t.columns, (Fields{"elev deg"}));
  ASSERT_EQ(t.time.size(), 2);  // "0,1" is not a time: that row is no frame
  ASSERT_EQ(t.issues.size(), 1u);
  EXPECT_NE(t.issues[0].message.find("a.csv line 5 (data row 2), column 'time': '0,1' is not a number"),
            std::string::npos)
      << t.issues[0].message;
}
