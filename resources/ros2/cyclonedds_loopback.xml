<?xml version="1.0" encoding="UTF-8"?>
<!-- Cyclone DDS on this machine only: what activegaze's --ros2-loopback applies, for the ROS 2
     nodes that talk to it here (CYCLONEDDS_URI=file:///usr/share/activegaze/resources/ros2/cyclonedds_loopback.xml,
     RMW_IMPLEMENTATION=rmw_cyclonedds_cpp). Loopback interface, no multicast, unicast discovery
     to 127.0.0.1 with participant indices chosen automatically (docs/ros2.md). -->
<CycloneDDS>
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface address="127.0.0.1"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>50</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
