<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Cyclone DDS domain configuration for groundcell peers of a mesh that spans hosts (or network
  namespaces): the companion of qos/fastdds/groundcell_udpv4.xml, UDPv4 with multicast discovery
  on the host's network interface. A Cyclone peer (the evaluator) started with that Fast DDS
  profile file uses this one (services/evaluator). Cyclone cannot be a client of a Fast DDS
  Discovery Server: a mesh discovered through one leaves the evaluator out (docs/hosts.md).
  Topic QoS is read from the Fast DDS profiles, as for qos/cyclonedds.xml.
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface autodetermine="true" />
      </Interfaces>
      <AllowMulticast>true</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>120</MaxAutoParticipantIndex>
    </Discovery>
  </Domain>
</CycloneDDS>
