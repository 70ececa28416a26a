<?xml version="1.0" encoding="UTF-8" ?>
<!--
  TetherDuo's Fast DDS profile for the operator's `duo` on a Wi-Fi duo (installed as
  /etc/duo/dds/discovery-super-client.xml): discovery-client.xml, but a SUPER_CLIENT. Select
  it on the laptop: DUO_DDS_PROFILE=/etc/duo/dds/discovery-super-client.xml in its
  /etc/duo/environment (docs/operations.md).
  - Why not a CLIENT: in Fast DDS 2.9's discovery server mode the server tells a CLIENT only
    about the endpoints that match its own readers and writers, so a CLIENT sees no topic or
    service it does not use itself: `duo service list` and `duo record` would find nothing,
    and `duo mission run` would record only what it reads. A SUPER_CLIENT is told everything
    the server knows, as simple discovery would show it.
  - The server, its GUID prefix and the transports: as discovery-client.xml.

  EDIT THE SERVER'S ADDRESS: 192.168.50.1 below is a placeholder for the planning host's
  address (DUO_DISCOVERY_ADDRESS in its /etc/duo/environment); the port is the server's
  (DUO_DISCOVERY_PORT, 11811 by default).
-->
<!-- Transport ids differ between the three files: Fast DDS refuses a file that defines an id
     another file loaded in the process already has. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>duo_super_client_udp</transport_id>
        <type>UDPv4</type>
        <sendBufferSize>4194304</sendBufferSize>
        <receiveBufferSize>4194304</receiveBufferSize>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>duo_super_client_shm</transport_id>
        <type>SHM</type>
        <healthy_check_timeout_ms>200</healthy_check_timeout_ms>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="tetherduo_discovery_super_client" is_default_profile="true">
      <rtps>
        <builtin>
          <discovery_config>
            <discoveryProtocol>SUPER_CLIENT</discoveryProtocol>
            <discoveryServersList>
              <RemoteServer prefix="44.53.00.5f.45.50.52.4f.53.49.4d.41">
                <metatrafficUnicastLocatorList>
                  <locator>
                    <udpv4>
                      <!-- PLACEHOLDER: the planning host's address -->
                      <address>192.168.50.1</address>
                      <port>11811</port>
                    </udpv4>
                  </locator>
                </metatrafficUnicastLocatorList>
              </RemoteServer>
            </discoveryServersList>
          </discovery_config>
          <!-- Multicast off: with no metatraffic locators of its own, Fast DDS would also
               listen on the domain's multicast group (239.255.0.1) for simple discovery.
               0.0.0.0: every interface, at the participant's usual unicast port. -->
          <metatrafficUnicastLocatorList>
            <locator>
              <udpv4>
                <address>0.0.0.0</address>
              </udpv4>
            </locator>
          </metatrafficUnicastLocatorList>
        </builtin>
        <userTransports>
          <transport_id>duo_super_client_shm</transport_id>
          <transport_id>duo_super_client_udp</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <sendSocketBufferSize>4194304</sendSocketBufferSize>
        <listenSocketBufferSize>4194304</listenSocketBufferSize>
      </rtps>
    </participant>
  </profiles>
</dds>
