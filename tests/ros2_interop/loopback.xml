<?xml version="1.0" encoding="UTF-8"?>
<!-- Our side of the ROS 2 interoperability tests: UDPv4 on 127.0.0.1 only, as ROS 2's
     ROS_LOCALHOST_ONLY makes rmw_fastrtps do. Cyclone DDS bound to the loopback interface
     drops a participant whose locators are all elsewhere (Fast DDS's default announces the
     machine's other addresses, not 127.0.0.1), so both sides keep to loopback. -->
<profiles xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <transport_descriptors>
    <transport_descriptor>
      <transport_id>loopback_udp</transport_id>
      <type>UDPv4</type>
      <interfaceWhiteList>
        <address>127.0.0.1</address>
      </interfaceWhiteList>
    </transport_descriptor>
  </transport_descriptors>
  <participant profile_name="loopback" is_default_profile="true">
    <rtps>
      <userTransports>
        <transport_id>loopback_udp</transport_id>
      </userTransports>
      <useBuiltinTransports>false</useBuiltinTransports>
    </rtps>
  </participant>
</profiles>
