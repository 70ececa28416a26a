<?xml version="1.0" encoding="UTF-8" ?>
<!--
  TetherDuo's default Fast DDS profile: a wired LAN (installed as /etc/duo/dds/lan.xml). Every
  program uses it when /etc/duo/environment says DUO_DDS_PROFILE=/etc/duo/dds/lan.xml (an
  exported DUO_DDS_PROFILE or a program's dds-profile option wins: docs/operations.md).
  - Discovery: Fast DDS's simple discovery, over UDP multicast (239.255.0.1), so every machine
    of the domain finds the others with nothing configured. On Wi-Fi, where multicast is lossy
    or filtered, use discovery-client.xml instead.
  - UDPv4 between machines, shared memory within one (a Pi's bridge and controller).
  - 4 MiB socket buffers: a planning request carries a whole occupancy grid and its samples are
    fragmented; on stock buffers a reliable reader can lose fragments. The kernel caps them at
    net.core.rmem_max / wmem_max: deploy/sysctl/90-tetherduo.conf raises those.
-->
<!-- Transport ids differ between the three files: Fast DDS refuses a file that defines an id
     another file loaded in the process already has. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>duo_lan_udp</transport_id>
        <type>UDPv4</type>
        <sendBufferSize>4194304</sendBufferSize>
        <receiveBufferSize>4194304</receiveBufferSize>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>duo_lan_shm</transport_id>
        <type>SHM</type>
        <!-- A dead reader's port is given up after 200 ms (default 1 s) so that a writer
             never stalls longer than that when a peer process dies. -->
        <healthy_check_timeout_ms>200</healthy_check_timeout_ms>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="tetherduo_lan" is_default_profile="true">
      <rtps>
        <userTransports>
          <transport_id>duo_lan_shm</transport_id>
          <transport_id>duo_lan_udp</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <sendSocketBufferSize>4194304</sendSocketBufferSize>
        <listenSocketBufferSize>4194304</listenSocketBufferSize>
      </rtps>
    </participant>
  </profiles>
</dds>
