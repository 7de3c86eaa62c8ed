<?xml version="1.0" encoding="UTF-8" ?>
<!--
  groundcell QoS profiles for a mesh that spans hosts (or network namespaces): UDPv4 on every
  interface with multicast discovery. The topic profiles are the same as in groundcell.xml, the
  single-host default (a test checks that they match), but for the writers' heartbeat period:
  10 ms here (<times>), so a datagram lost on a link is resent within a stage's budget; Fast
  DDS's default 3 s would let the record's lifespan run out first. The single-host profile keeps
  the default: on loopback nothing is lost but under overload, and there the extra heartbeats
  cost more than they save (docs/hosts.md).

  No intraprocess delivery (library_settings): with it, a service deadlocked under faults. Fast
  DDS 2.9 calls a reader's listener with that reader's mutex held, and delivers a sample written
  by the same participant inside write(), taking the local readers' mutexes. The watchdog's tick
  (holding the service mutex) wrote a verdict, which took its own verdict reader's mutex, while a
  receive thread held that reader's mutex and waited for the service mutex in the listener; its
  heartbeat thread then waited too (its heartbeat is delivered to its own heartbeat reader). Seen
  with gdb during the chaos bench; the supervisor killed the watchdog as hung after 10 s and the
  turns it should have closed were lost. Without it, a sample for a local reader goes through the
  loopback socket and a receive thread, so locks are always taken reader first, then service.
  No topic has a finite LIVELINESS lease either: nothing relies on liveliness (health is the
  heartbeat DEADLINE and the watchdog), and the writer-liveliness protocol took part in the same
  lock cycle in the first deadlock seen.

  Each topic (common/include/groundcell/topics.hpp) names one profile; the data_writer and the
  data_reader profile of that name are used for its writers and readers.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <!-- no intraprocess delivery: see the comment at the top -->
  <library_settings>
    <intraprocess_delivery>OFF</intraprocess_delivery>
  </library_settings>
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>gc_udpv4</transport_id>
        <type>UDPv4</type>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="groundcell.participant">
      <rtps>
        <name>groundcell</name>
        <userTransports><transport_id>gc_udpv4</transport_id></userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>3</sec><nanosec>0</nanosec></leaseDuration>
            <leaseAnnouncement><sec>0</sec><nanosec>500000000</nanosec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>

    <data_writer profile_name="heartbeat">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos><max_samples>128</max_samples><max_instances>128</max_instances><max_samples_per_instance>1</max_samples_per_instance><allocated_samples>16</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>0</sec><nanosec>100000000</nanosec></max_blocking_time></reliability>
        <deadline><period><sec>0</sec><nanosec>250000000</nanosec></period></deadline>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>10000000</nanosec></heartbeatPeriod>
      </times>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_writer>

    <data_writer profile_name="service_state">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos><max_samples>128</max_samples><max_instances>128</max_instances><max_samples_per_instance>1</max_samples_per_instance><allocated_samples>16</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>0</sec><nanosec>100000000</nanosec></max_blocking_time></reliability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>10000000</nanosec></heartbeatPeriod>
      </times>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_writer>

    <data_writer profile_name="playback">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>2000</depth></historyQos>
        <resourceLimitsQos><max_samples>2000</max_samples><max_instances>1</max_instances><max_samples_per_instance>2000</max_samples_per_instance><allocated_samples>16</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>0</sec><nanosec>100000000</nanosec></max_blocking_time></reliability>
        <lifespan><duration><sec>30</sec><nanosec>0</nanosec></duration></lifespan>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>10000000</nanosec></heartbeatPeriod>
      </times>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_writer>

    <data_writer profile_name="pipeline">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>2000</depth></historyQos>
        <resourceLimitsQos><max_samples>2000</max_samples><max_instances>1</max_instances><max_samples_per_instance>2000</max_samples_per_instance><allocated_samples>16</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>0</sec><nanosec>100000000</nanosec></max_blocking_time></reliability>
        <lifespan><duration><sec>30</sec><nanosec>0</nanosec></duration></lifespan>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>10000000</nanosec></heartbeatPeriod>
      </times>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_writer>
    <!--
      The mesh's entry, admission by the transport: instructions and answers are kept (KEEP_ALL)
      until every reader has acknowledged them, at most 100, and a write that finds 100 not yet
      acknowledged waits 1 ms and is refused. The client reports it at once as reject(overloaded)
      at the entry (tools/cli/pipeline_client.cpp), so an instruction the mesh cannot take up never
      enters it. With KEEP_LAST 2000 the writer dropped the oldest instead: at 1000/s the readers
      that fell behind (the watchdog, the ledger, the schema gate) lost instructions and verdicts,
      and turns nobody saw were never closed (docs/architecture.md, "Overload").
    -->
    <data_writer profile_name="instruction">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos><max_samples>100</max_samples><max_instances>1</max_instances><max_samples_per_instance>100</max_samples_per_instance><allocated_samples>16</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>0</sec><nanosec>1000000</nanosec></max_blocking_time></reliability>
        <deadline><period><sec>0</sec><nanosec>250000000</nanosec></period></deadline>
        <lifespan><duration><sec>2</sec><nanosec>0</nanosec></duration></lifespan>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>10000000</nanosec></heartbeatPeriod>
      </times>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_writer>
    <data_writer profile_name="pipeline.candidate">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>2000</depth></historyQos>
        <resourceLimitsQos><max_samples>2000</max_samples><max_instances>1</max_instances><max_samples_per_instance>2000</max_samples_per_instance><allocated_samples>16</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>0</sec><nanosec>100000000</nanosec></max_blocking_time></reliability>
        <deadline><period><sec>0</sec><nanosec>250000000</nanosec></period></deadline>
        <lifespan><duration><sec>2</sec><nanosec>0</nanosec></duration></lifespan>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>10000000</nanosec></heartbeatPeriod>
      </times>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_writer>
    <data_writer profile_name="pipeline.intent">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>2000</depth></historyQos>
        <resourceLimitsQos><max_samples>2000</max_samples><max_instances>1</max_instances><max_samples_per_instance>2000</max_samples_per_instance><allocated_samples>16</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>0</sec><nanosec>100000000</nanosec></max_blocking_time></reliability>
        <deadline><period><sec>0</sec><nanosec>750000000</nanosec></period></deadline>
        <lifespan><duration><sec>2</sec><nanosec>0</nanosec></duration></lifespan>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>10000000</nanosec></heartbeatPeriod>
      </times>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_writer>
    <data_writer profile_name="pipeline.grounded">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>2000</depth></historyQos>
        <resourceLimitsQos><max_samples>2000</max_samples><max_instances>1</max_instances><max_samples_per_instance>2000</max_samples_per_instance><allocated_samples>16</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>0</sec><nanosec>100000000</nanosec></max_blocking_time></reliability>
        <deadline><period><sec>0</sec><nanosec>500000000</nanosec></period></deadline>
        <lifespan><duration><sec>2</sec><nanosec>0</nanosec></duration></lifespan>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>10000000</nanosec></heartbeatPeriod>
      </times>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_writer>
    <data_writer profile_name="pipeline.fresh">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>2000</depth></historyQos>
        <resourceLimitsQos><max_samples>2000</max_samples><max_instances>1</max_instances><max_samples_per_instance>2000</max_samples_per_instance><allocated_samples>16</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>0</sec><nanosec>100000000</nanosec></max_blocking_time></reliability>
        <deadline><period><sec>0</sec><nanosec>500000000</nanosec></period></deadline>
        <lifespan><duration><sec>2</sec><nanosec>0</nanosec></duration></lifespan>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>10000000</nanosec></heartbeatPeriod>
      </times>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_writer>
    <data_writer profile_name="pipeline.proposal">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>2000</depth></historyQos>
        <resourceLimitsQos><max_samples>2000</max_samples><max_instances>1</max_instances><max_samples_per_instance>2000</max_samples_per_instance><allocated_samples>16</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>0</sec><nanosec>100000000</nanosec></max_blocking_time></reliability>
        <deadline><period><sec>0</sec><nanosec>750000000</nanosec></period></deadline>
        <lifespan><duration><sec>2</sec><nanosec>0</nanosec></duration></lifespan>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>10000000</nanosec></heartbeatPeriod>
      </times>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_writer>
    <data_writer profile_name="pipeline.projected">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>2000</depth></historyQos>
        <resourceLimitsQos><max_samples>2000</max_samples><max_instances>1</max_instances><max_samples_per_instance>2000</max_samples_per_instance><allocated_samples>16</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>0</sec><nanosec>100000000</nanosec></max_blocking_time></reliability>
        <deadline><period><sec>0</sec><nanosec>250000000</nanosec></period></deadline>
        <lifespan><duration><sec>2</sec><nanosec>0</nanosec></duration></lifespan>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>10000000</nanosec></heartbeatPeriod>
      </times>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_writer>

    <data_writer profile_name="verdict">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>2000</depth></historyQos>
        <resourceLimitsQos><max_samples>2000</max_samples><max_instances>1</max_instances><max_samples_per_instance>2000</max_samples_per_instance><allocated_samples>16</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>0</sec><nanosec>100000000</nanosec></max_blocking_time></reliability>
        <lifespan><duration><sec>30</sec><nanosec>0</nanosec></duration></lifespan>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>10000000</nanosec></heartbeatPeriod>
      </times>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_writer>

    <data_writer profile_name="scene">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>64</depth></historyQos>
        <resourceLimitsQos><max_samples>64</max_samples><max_instances>1</max_instances><max_samples_per_instance>64</max_samples_per_instance><allocated_samples>4</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>0</sec><nanosec>100000000</nanosec></max_blocking_time></reliability>
        <deadline><period><sec>1</sec><nanosec>0</nanosec></period></deadline>
        <lifespan><duration><sec>5</sec><nanosec>0</nanosec></duration></lifespan>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>10000000</nanosec></heartbeatPeriod>
      </times>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_writer>

    <data_writer profile_name="approval">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>256</depth></historyQos>
        <resourceLimitsQos><max_samples>256</max_samples><max_instances>1</max_instances><max_samples_per_instance>256</max_samples_per_instance><allocated_samples>16</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>0</sec><nanosec>100000000</nanosec></max_blocking_time></reliability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>10000000</nanosec></heartbeatPeriod>
      </times>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_writer>

    <data_writer profile_name="security">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1000</depth></historyQos>
        <resourceLimitsQos><max_samples>1000</max_samples><max_instances>1</max_instances><max_samples_per_instance>1000</max_samples_per_instance><allocated_samples>16</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>0</sec><nanosec>100000000</nanosec></max_blocking_time></reliability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>10000000</nanosec></heartbeatPeriod>
      </times>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_writer>

    <data_writer profile_name="bench">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>16</depth></historyQos>
        <resourceLimitsQos><max_samples>16</max_samples><max_instances>1</max_instances><max_samples_per_instance>16</max_samples_per_instance><allocated_samples>16</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>VOLATILE</kind></durability>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>0</sec><nanosec>100000000</nanosec></max_blocking_time></reliability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>10000000</nanosec></heartbeatPeriod>
      </times>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_writer>

    <data_reader profile_name="heartbeat">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos><max_samples>128</max_samples><max_instances>128</max_instances><max_samples_per_instance>1</max_samples_per_instance><allocated_samples>16</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <reliability><kind>RELIABLE</kind></reliability>
        <deadline><period><sec>0</sec><nanosec>250000000</nanosec></period></deadline>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_reader>

    <data_reader profile_name="service_state">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos><max_samples>128</max_samples><max_instances>128</max_instances><max_samples_per_instance>1</max_samples_per_instance><allocated_samples>16</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <reliability><kind>RELIABLE</kind></reliability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_reader>

    <data_reader profile_name="playback">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>2000</depth></historyQos>
        <resourceLimitsQos><max_samples>2000</max_samples><max_instances>1</max_instances><max_samples_per_instance>2000</max_samples_per_instance><allocated_samples>16</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <reliability><kind>RELIABLE</kind></reliability>
        <lifespan><duration><sec>30</sec><nanosec>0</nanosec></duration></lifespan>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_reader>

    <data_reader profile_name="pipeline">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>2000</depth></historyQos>
        <resourceLimitsQos><max_samples>2000</max_samples><max_instances>1</max_instances><max_samples_per_instance>2000</max_samples_per_instance><allocated_samples>16</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <reliability><kind>RELIABLE</kind></reliability>
        <lifespan><duration><sec>30</sec><nanosec>0</nanosec></duration></lifespan>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_reader>
    <data_reader profile_name="instruction">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>2000</depth></historyQos>
        <resourceLimitsQos><max_samples>2000</max_samples><max_instances>1</max_instances><max_samples_per_instance>2000</max_samples_per_instance><allocated_samples>16</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <reliability><kind>RELIABLE</kind></reliability>
        <deadline><period><sec>0</sec><nanosec>250000000</nanosec></period></deadline>
        <lifespan><duration><sec>0</sec><nanosec>250000000</nanosec></duration></lifespan>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_reader>
    <data_reader profile_name="pipeline.candidate">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>2000</depth></historyQos>
        <resourceLimitsQos><max_samples>2000</max_samples><max_instances>1</max_instances><max_samples_per_instance>2000</max_samples_per_instance><allocated_samples>16</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <reliability><kind>RELIABLE</kind></reliability>
        <deadline><period><sec>0</sec><nanosec>250000000</nanosec></period></deadline>
        <lifespan><duration><sec>0</sec><nanosec>250000000</nanosec></duration></lifespan>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_reader>
    <data_reader profile_name="pipeline.intent">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>2000</depth></historyQos>
        <resourceLimitsQos><max_samples>2000</max_samples><max_instances>1</max_instances><max_samples_per_instance>2000</max_samples_per_instance><allocated_samples>16</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <reliability><kind>RELIABLE</kind></reliability>
        <deadline><period><sec>0</sec><nanosec>750000000</nanosec></period></deadline>
        <lifespan><duration><sec>0</sec><nanosec>750000000</nanosec></duration></lifespan>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_reader>
    <data_reader profile_name="pipeline.grounded">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>2000</depth></historyQos>
        <resourceLimitsQos><max_samples>2000</max_samples><max_instances>1</max_instances><max_samples_per_instance>2000</max_samples_per_instance><allocated_samples>16</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <reliability><kind>RELIABLE</kind></reliability>
        <deadline><period><sec>0</sec><nanosec>500000000</nanosec></period></deadline>
        <lifespan><duration><sec>0</sec><nanosec>500000000</nanosec></duration></lifespan>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_reader>
    <data_reader profile_name="pipeline.fresh">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>2000</depth></historyQos>
        <resourceLimitsQos><max_samples>2000</max_samples><max_instances>1</max_instances><max_samples_per_instance>2000</max_samples_per_instance><allocated_samples>16</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <reliability><kind>RELIABLE</kind></reliability>
        <deadline><period><sec>0</sec><nanosec>500000000</nanosec></period></deadline>
        <lifespan><duration><sec>0</sec><nanosec>500000000</nanosec></duration></lifespan>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_reader>
    <data_reader profile_name="pipeline.proposal">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>2000</depth></historyQos>
        <resourceLimitsQos><max_samples>2000</max_samples><max_instances>1</max_instances><max_samples_per_instance>2000</max_samples_per_instance><allocated_samples>16</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <reliability><kind>RELIABLE</kind></reliability>
        <deadline><period><sec>0</sec><nanosec>750000000</nanosec></period></deadline>
        <lifespan><duration><sec>0</sec><nanosec>750000000</nanosec></duration></lifespan>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_reader>
    <data_reader profile_name="pipeline.projected">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>2000</depth></historyQos>
        <resourceLimitsQos><max_samples>2000</max_samples><max_instances>1</max_instances><max_samples_per_instance>2000</max_samples_per_instance><allocated_samples>16</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <reliability><kind>RELIABLE</kind></reliability>
        <deadline><period><sec>0</sec><nanosec>250000000</nanosec></period></deadline>
        <lifespan><duration><sec>0</sec><nanosec>250000000</nanosec></duration></lifespan>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_reader>

    <data_reader profile_name="verdict">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>2000</depth></historyQos>
        <resourceLimitsQos><max_samples>2000</max_samples><max_instances>1</max_instances><max_samples_per_instance>2000</max_samples_per_instance><allocated_samples>16</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <reliability><kind>RELIABLE</kind></reliability>
        <lifespan><duration><sec>30</sec><nanosec>0</nanosec></duration></lifespan>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_reader>

    <data_reader profile_name="scene">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>64</depth></historyQos>
        <resourceLimitsQos><max_samples>64</max_samples><max_instances>1</max_instances><max_samples_per_instance>64</max_samples_per_instance><allocated_samples>4</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <reliability><kind>RELIABLE</kind></reliability>
        <deadline><period><sec>1</sec><nanosec>0</nanosec></period></deadline>
        <lifespan><duration><sec>5</sec><nanosec>0</nanosec></duration></lifespan>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_reader>

    <data_reader profile_name="approval">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>256</depth></historyQos>
        <resourceLimitsQos><max_samples>256</max_samples><max_instances>1</max_instances><max_samples_per_instance>256</max_samples_per_instance><allocated_samples>16</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <reliability><kind>RELIABLE</kind></reliability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_reader>

    <data_reader profile_name="security">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1000</depth></historyQos>
        <resourceLimitsQos><max_samples>1000</max_samples><max_instances>1</max_instances><max_samples_per_instance>1000</max_samples_per_instance><allocated_samples>16</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <reliability><kind>RELIABLE</kind></reliability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_reader>

    <data_reader profile_name="bench">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>16</depth></historyQos>
        <resourceLimitsQos><max_samples>16</max_samples><max_instances>1</max_instances><max_samples_per_instance>16</max_samples_per_instance><allocated_samples>16</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>VOLATILE</kind></durability>
        <reliability><kind>RELIABLE</kind></reliability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_reader>
  </profiles>
</dds>
