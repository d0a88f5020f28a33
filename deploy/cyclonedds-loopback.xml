<?xml version="1.0" encoding="UTF-8" ?>
<!-- Cyclone DDS on loopback only (docs/DDS.md). Multicast does not work on lo, so
     discovery goes to unicast peers on 127.0.0.1; participant indices pick the ports.
     lo's MTU is 64 KiB, so RTPS messages may be that large too, instead of Cyclone's
     14720 B of 1344 B fragments: a 10,000-float commit then leaves as one datagram per
     reader, which halved its fan-out p50 and p99 (docs/COMPARE.md). -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface address="127.0.0.1"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
      <MaxMessageSize>65000B</MaxMessageSize>
      <FragmentSize>62000B</FragmentSize>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>60</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
