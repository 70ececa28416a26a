<?xml version="1.0" encoding="UTF-8" ?>
<!--
  TetherDuo's Fast DDS profile for Wi-Fi: a Discovery Server (installed as
  /etc/duo/dds/discovery-client.xml). For the robots' programs, duo-planner and duo-sim; the
  operator's `duo` takes discovery-super-client.xml. Select it in /etc/duo/environment:
  DUO_DDS_PROFILE=/etc/duo/dds/discovery-client.xml (docs/operations.md).
  - Discovery: the planning host runs the server (duo-discovery.service: Debian's
    fast-discovery-server -i 0, listening on UDP 11811). Every other participant is a CLIENT
    that speaks to that server only, by unicast, and joins no multicast group (below): Wi-Fi
    access points often drop or rate-limit multicast. Data still flows directly between the
    participants.
  - The server's GUID prefix is what `fast-discovery-server -i 0` takes (Fast DDS 2.9's
    44.53.<id>.5f.45.50.52.4f.53.49.4d.41, id 0); a server started with another -i needs its
    third octet here.
  - Transports and buffers as lan.xml: shared memory within a machine, UDPv4 between machines,
    4 MiB socket buffers, SHM health check 200 ms.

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
        <transport_id>duo_client_udp</transport_id>
        <type>UDPv4</type>
        <sendBufferSize>4194304</sendBufferSize>
        <receiveBufferSize>4194304</receiveBufferSize>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>duo_client_shm</transport_id>
        <type>SHM</type>
        <healthy_check_timeout_ms>200</healthy_check_timeout_ms>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="tetherduo_discovery_client" is_default_profile="true">
      <rtps>
        <builtin>
          <discovery_config>
            <discoveryProtocol>CLIENT</discoveryProtocol>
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
          <transport_id>duo_client_shm</transport_id>
          <transport_id>duo_client_udp</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <sendSocketBufferSize>4194304</sendSocketBufferSize>
        <listenSocketBufferSize>4194304</listenSocketBufferSize>
      </rtps>
    </participant>
  </profiles>
</dds>
