<?xml version="1.0" encoding="UTF-8" ?>
<!-- Cyclone DDS on a LAN (docs/DDS.md, "Running over DDS"): `--dds-config lan`.
     Discovery and data go by multicast on one real interface, so hosts find each
     other with no list of peers and a commit leaves a host once however many nodes
     read it.
     What to change for your network:
       - the interface: autodetermine takes the first interface that is up, not
         loopback and multicast-capable. On a host with several (a second NIC, a VPN,
         docker0) name the one on the display network instead:
           <NetworkInterface name="eth1"/>      (`ip link` lists the names)
         aquapool-bench multihost needs no change: each of its namespaces has one.
       - a network that drops multicast (some switches, Wi-Fi, clouds): set
         AllowMulticast to false and list every host under Discovery/Peers, as
         cyclonedds-loopback.xml does for 127.0.0.1.
       - several rooms on one LAN: give each its own domain (`--dds-domain N`), not
         another file. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface autodetermine="true"/>
      </Interfaces>
      <AllowMulticast>true</AllowMulticast>
    </General>
  </Domain>
</CycloneDDS>
