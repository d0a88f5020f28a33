<?xml version="1.0" encoding="UTF-8" ?>
<!-- deploy/cyclonedds-loopback.xml with 64 KB RTPS messages instead of Cyclone's
     default 14720 B / 1344 B fragments: a 10,000-float commit then leaves the writer
     as one datagram per reader instead of several. An alternative measured by
     aquapool-bench compare with its dds-config option (docs/COMPARE.md), not the transport's default. -->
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
