// no_pictures_test.cpp — the machine layer alone (sds_machine, no render layer, no Cairo
// linked): everything runs, and a picture file is refused with the reason.
#include <gtest/gtest.h>

#include <sstream>

#include "emulator/machine.h"

using namespace sds;

TEST(MachineWithoutPictures, AttPlotSaysPicturesAreNotAvailable) {
  ASSERT_EQ(io::picture_writer(), nullptr);
  std::ostringstream out, err;
  Machine m(out, err);
  EXPECT_FALSE(m.console().execute("att plot fig.png"));
  EXPECT_NE(err.str().find("fig.png: pictures are not available in this build"), std::string::npos) << err.str();
  EXPECT_FALSE(m.console().execute("att scope tube.svg"));
  EXPECT_NE(err.str().find("tube.svg: pictures are not available in this build"), std::string::npos) << err.str();
  // The D-A samples still go to their CSV file, and the machine runs.
  EXPECT_TRUE(m.console().execute("att dac " + testing::TempDir() + "da.csv")) << err.str();
  m.cpu().memory().write(0100, 0);  // HLT
  m.cpu().regs().p = 0100;
  EXPECT_EQ(m.run().reason, StopReason::Halt);
}
