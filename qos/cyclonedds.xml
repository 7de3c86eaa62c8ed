<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Cyclone DDS domain configuration for groundcell peers on one host (loopback). Loopback has no
  multicast, so discovery is unicast to 127.0.0.1 with automatic participant indices (raised
  above the default so a whole mesh plus tools fits). Topic QoS for Cyclone peers is not set
  here: it is read from the same profiles as Fast DDS (qos/fastdds/groundcell.xml) by
  common/src/cyclone_qos.cpp, so the two vendors cannot drift apart.
  Use: CYCLONEDDS_URI=file://<repo>/qos/cyclonedds.xml
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="lo" />
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>120</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1" />
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
