// The input of `fleetplan serve` in batches of the lines that have arrived (line_batches.h).
#include "dispatcher/live/line_batches.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <string>
#include <thread>
#include <vector>

namespace fleetplan::dispatcher {
namespace {

// A pipe whose write end a test writes to, and closes to end the input.
class Pipe {
 public:
  Pipe() { EXPECT_EQ(::pipe(fds_), 0); }
  ~Pipe() {
    close_writer();
    ::close(fds_[0]);
  }
  int reader() const { return fds_[0]; }
  void write(const std::string& bytes) {
    ASSERT_EQ(::write(fds_[1], bytes.data(), bytes.size()), static_cast<ssize_t>(bytes.size()));
  }
  void close_writer() {
    if (fds_[1] >= 0) ::close(fds_[1]);
    fds_[1] = -1;
  }

 private:
  int fds_[2] = {-1, -1};
};

TEST(LineBatchesTest, ABatchIsTheWholeLinesThatHaveArrived) {
  Pipe pipe;
  LineBatches input(pipe.reader(), 1024, 64, 1 << 20);
  pipe.write("a\nb\nc");  // c is not whole yet
  std::vector<std::string> lines;
  ASSERT_TRUE(input.next(lines));
  EXPECT_EQ(lines, (std::vector<std::string>{"a", "b"}));
  pipe.write("d\n\ne\n");
  ASSERT_TRUE(input.next(lines));
  EXPECT_EQ(lines, (std::vector<std::string>{"cd", "", "e"}));
  pipe.write("last");
  pipe.close_writer();
  ASSERT_TRUE(input.next(lines));
  EXPECT_EQ(lines, (std::vector<std::string>{"last"}));  // counts at the end of the input
  EXPECT_FALSE(input.next(lines));
  EXPECT_TRUE(lines.empty());
}

TEST(LineBatchesTest, ABatchHasAtMostMaxLinesAndMaxBytesPastItsFirstLine) {
  Pipe pipe;
  LineBatches input(pipe.reader(), 1024, 3, 5);
  pipe.write("1\n2\n3\n4\n4567890\nabcdefgh\nx\n");
  pipe.close_writer();
  std::vector<std::vector<std::string>> batches;
  for (std::vector<std::string> lines; input.next(lines);) batches.push_back(lines);
  EXPECT_EQ(batches, (std::vector<std::vector<std::string>>{
                         {"1", "2", "3"}, {"4", "4567890"}, {"abcdefgh"}, {"x"}}));
}

// At most the limit of a line is kept (and one byte more, to tell it is longer).
TEST(LineBatchesTest, AnOverlongLineIsConsumedWholeAndNotKept) {
  Pipe pipe;
  LineBatches input(pipe.reader(), 1024, 64, 1 << 20);
  std::thread writer([&] {
    // In pieces, as a pipe gives them: the line spans many reads.
    for (int k = 0; k < 300; ++k) pipe.write(std::string(1000, 'x'));
    pipe.write("\nshort\n");
    pipe.close_writer();
  });
  std::vector<std::string> all;
  for (std::vector<std::string> lines; input.next(lines);) {
    all.insert(all.end(), lines.begin(), lines.end());
  }
  writer.join();
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[0].size(), 1025u);
  EXPECT_EQ(all[1], "short");
}

// A batch never waits for more than its first line: with nothing more written, what has
// arrived is given at once.
TEST(LineBatchesTest, ABatchDoesNotWaitForLaterLines) {
  Pipe pipe;
  LineBatches input(pipe.reader(), 1024, 64, 1 << 20);
  pipe.write("only\n");
  std::vector<std::string> lines;
  ASSERT_TRUE(input.next(lines));  // the write end stays open: this must not block
  EXPECT_EQ(lines, (std::vector<std::string>{"only"}));
}

}  // namespace
}  // namespace fleetplan::dispatcher
