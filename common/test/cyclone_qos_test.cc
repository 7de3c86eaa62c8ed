// The Cyclone side of the QoS profiles matches what Fast DDS reads from the same file.
#include "groundcell/cyclone_qos.hpp"

#include <gtest/gtest.h>

namespace groundcell {
namespace {

const QosLibrary& Lib() {
  static const QosLibrary lib = QosLibrary::LoadFastDdsXml(std::string(GC_SOURCE_DIR) + "/qos/fastdds/groundcell.xml");
  return lib;
}

TEST(CycloneQosTest, HeartbeatReaderProfile) {
  dds_qos_t* q = ToCycloneQos(*Lib().Reader("heartbeat"));
  dds_reliability_kind_t rel;
  dds_duration_t blocking;
  ASSERT_TRUE(dds_qget_reliability(q, &rel, &blocking));
  EXPECT_EQ(rel, DDS_RELIABILITY_RELIABLE);
  dds_durability_kind_t dur;
  ASSERT_TRUE(dds_qget_durability(q, &dur));
  EXPECT_EQ(dur, DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_history_kind_t hist;
  int32_t depth = 0;
  ASSERT_TRUE(dds_qget_history(q, &hist, &depth));
  EXPECT_EQ(hist, DDS_HISTORY_KEEP_LAST);
  EXPECT_EQ(depth, 1);
  dds_duration_t deadline = 0;
  ASSERT_TRUE(dds_qget_deadline(q, &deadline));
  EXPECT_EQ(deadline, DDS_MSECS(250));
  int32_t max_samples = 0, max_instances = 0, per_instance = 0;
  ASSERT_TRUE(dds_qget_resource_limits(q, &max_samples, &max_instances, &per_instance));
  EXPECT_EQ(max_samples, 128);
  EXPECT_EQ(max_instances, 128);
  EXPECT_EQ(per_instance, 1);
  dds_delete_qos(q);
}

TEST(CycloneQosTest, PipelineWriterHasLifespanAndNoDeadline) {
  dds_qos_t* q = ToCycloneQos(*Lib().Writer("pipeline"));
  dds_duration_t lifespan = 0;
  ASSERT_TRUE(dds_qget_lifespan(q, &lifespan));
  EXPECT_EQ(lifespan, DDS_SECS(30));
  dds_duration_t deadline = 0;
  EXPECT_FALSE(dds_qget_deadline(q, &deadline));
  dds_durability_kind_t dur;
  ASSERT_TRUE(dds_qget_durability(q, &dur));
  EXPECT_EQ(dur, DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_liveliness_kind_t lk;
  dds_duration_t lease = 0;
  ASSERT_TRUE(dds_qget_liveliness(q, &lk, &lease));
  EXPECT_EQ(lk, DDS_LIVELINESS_AUTOMATIC);
  EXPECT_EQ(lease, DDS_INFINITY);  // no finite lease (qos/fastdds/groundcell.xml says why)
  dds_delete_qos(q);
}

}  // namespace
}  // namespace groundcell
