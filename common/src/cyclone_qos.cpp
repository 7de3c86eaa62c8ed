#include "groundcell/cyclone_qos.hpp"

namespace groundcell {

namespace {

dds_duration_t Dur(const std::optional<std::chrono::nanoseconds>& d) { return d ? d->count() : DDS_INFINITY; }

}  // namespace

dds_qos_t* ToCycloneQos(const QosProfile& p) {
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(q, p.reliability == QosProfile::Reliability::kReliable ? DDS_RELIABILITY_RELIABLE
                                                                              : DDS_RELIABILITY_BEST_EFFORT,
                       DDS_MSECS(100));
  dds_qset_durability(q, p.durability == QosProfile::Durability::kTransientLocal ? DDS_DURABILITY_TRANSIENT_LOCAL
                                                                                  : DDS_DURABILITY_VOLATILE);
  dds_qset_history(q, p.history == QosProfile::History::kKeepLast ? DDS_HISTORY_KEEP_LAST : DDS_HISTORY_KEEP_ALL,
                   p.depth);
  if (p.deadline) dds_qset_deadline(q, Dur(p.deadline));
  if (p.lifespan) dds_qset_lifespan(q, Dur(p.lifespan));
  dds_liveliness_kind_t lk = DDS_LIVELINESS_AUTOMATIC;
  if (p.liveliness == QosProfile::Liveliness::kManualByParticipant) lk = DDS_LIVELINESS_MANUAL_BY_PARTICIPANT;
  if (p.liveliness == QosProfile::Liveliness::kManualByTopic) lk = DDS_LIVELINESS_MANUAL_BY_TOPIC;
  dds_qset_liveliness(q, lk, Dur(p.lease_duration));
  dds_qset_resource_limits(q, p.max_samples, p.max_instances, p.max_samples_per_instance);
  return q;
}

}  // namespace groundcell
