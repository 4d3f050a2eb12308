<?xml version="1.0" encoding="UTF-8"?>
<!--
  Fast DDS 2.x profile for a program outside the graph (a logger, a plotter,
  your own tool) that wants to join a running ddsbot graph on this host:

    FASTRTPS_DEFAULT_PROFILES_FILE=config/fastdds_client.xml ./my_tool

  It gives every participant the program creates with PARTICIPANT_QOS_DEFAULT
  the transport and discovery the graph's services use
  (services/dds/src/qos.cpp): UDPv4 on 127.0.0.1 only, no other transport,
  discovery by unicast to the well-known ports of this host. A stock
  participant (UDPv4 on every interface, shared memory, multicast discovery)
  announces addresses the graph does not send to, so it matches nothing.

  The profile carries transport and discovery only. Use the run's DDS domain
  and join its partition yourself, on your Publisher or Subscriber: both are
  on the launcher's first line ("DDS domain N, partition ddsbot-run-<id>").
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>ddsbot_loopback_udp</transport_id>
        <type>UDPv4</type>
        <!-- Send and listen on the loopback interface only, as the graph
             does: the graph's participants reach 127.0.0.1 and nothing else
             (the locators below are what this participant announces). -->
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
        <!-- An initial peer without a port stands for the discovery ports of
             participant ids 0 .. N-1 (default N = 4). Each process on the host
             takes the next free id, and a graph has more than four of them:
             32 is the graph's own range (kMaxParticipantsPerHost). -->
        <maxInitialPeersRange>32</maxInitialPeersRange>
      </transport_descriptor>
    </transport_descriptors>

    <!-- The default profile: applies to create_participant(domain,
         PARTICIPANT_QOS_DEFAULT), so the program needs no code for it. -->
    <participant profile_name="ddsbot_outside_client" is_default_profile="true">
      <rtps>
        <!-- Only the transport above: the built-in ones (UDPv4 on every
             interface, shared memory) would announce addresses the graph
             never reaches. -->
        <userTransports>
          <transport_id>ddsbot_loopback_udp</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <!-- User data (samples) on 127.0.0.1; no port: Fast DDS picks the
             well-known port of this participant's id. -->
        <defaultUnicastLocatorList>
          <locator>
            <udpv4>
              <address>127.0.0.1</address>
            </udpv4>
          </locator>
        </defaultUnicastLocatorList>
        <builtin>
          <!-- Discovery traffic on 127.0.0.1 at the well-known port of this
               participant's id (no port: Fast DDS fills it in), which is
               within the range the graph's participants announce to. -->
          <metatrafficUnicastLocatorList>
            <locator>
              <udpv4>
                <address>127.0.0.1</address>
              </udpv4>
            </locator>
          </metatrafficUnicastLocatorList>
          <!-- Announce to the discovery ports of participant ids 0..31 on
               this host (no port: the whole maxInitialPeersRange), where the
               graph's participants listen; the graph announces to this
               participant the same way, so discovery works from either side
               and in either order of start. There is no multicast discovery:
               the graph neither listens to nor sends it. -->
          <initialPeersList>
            <locator>
              <udpv4>
                <address>127.0.0.1</address>
              </udpv4>
            </locator>
          </initialPeersList>
        </builtin>
      </rtps>
    </participant>

    <!-- Default DataWriter and DataReader: Fast DDS's defaults but data
         sharing, which is automatic by default and maps segments in /dev/shm
         for every endpoint. The graph's endpoints have it off
         (services/dds/src/qos.cpp), so it would never be used with them. -->
    <data_writer profile_name="ddsbot_outside_writer" is_default_profile="true">
      <qos>
        <data_sharing>
          <kind>OFF</kind>
        </data_sharing>
      </qos>
    </data_writer>
    <data_reader profile_name="ddsbot_outside_reader" is_default_profile="true">
      <qos>
        <data_sharing>
          <kind>OFF</kind>
        </data_sharing>
      </qos>
    </data_reader>
  </profiles>
</dds>
