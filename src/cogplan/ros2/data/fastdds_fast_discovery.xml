<?xml version="1.0" encoding="UTF-8"?>
<!-- cogplan's default FastDDS profile for `cogplan ros2` and `cogplan perform`, used when
     FASTDDS_DEFAULT_PROFILES_FILE is not set. A participant announces itself every 0.5 s (not every 3 s),
     so a node or performer started later is found in about 0.1 s; a dead peer leaves the graph after 4 s
     (not 20 s); reliable writers send a heartbeat every 100 ms, so acknowledgements (and repairs of lost
     samples) come within a tenth of a second. -->
<dds xmlns="http://www.eprosima.com">
  <profiles>
    <participant profile_name="cogplan_fast_discovery" is_default_profile="true">
      <rtps>
        <builtin>
          <discovery_config>
            <initialAnnouncements>
              <count>20</count>
              <period><nanosec>100000000</nanosec></period>
            </initialAnnouncements>
            <leaseDuration><sec>4</sec></leaseDuration>
            <leaseAnnouncement><nanosec>500000000</nanosec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>
    <data_writer profile_name="cogplan_fast_heartbeat_writer" is_default_profile="true">
      <times>
        <heartbeat_period><nanosec>100000000</nanosec></heartbeat_period>
      </times>
    </data_writer>
  </profiles>
</dds>
