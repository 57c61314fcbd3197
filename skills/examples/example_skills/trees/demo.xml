<?xml version="1.0" encoding="UTF-8"?>
<!-- Uses the example plugin's two skills (hoist tick trees/demo.xml plus plugin libhoist_example_skills.so). -->
<root BTCPP_format="4" main_tree_to_execute="Demo">
  <BehaviorTree ID="Demo">
    <Sequence>
      <Script code="ready := false; i := 0; force_n := 0.0; timed_out := false"/>
      <!-- A "sensor" raises `ready` after 50 ms while WaitUntil waits for it. -->
      <Parallel success_count="2" failure_count="1">
        <Sequence>
          <Sleep msec="50"/>
          <Script code="ready := true"/>
        </Sequence>
        <WaitUntil condition="ready" timeout_msec="1000" waited_msec="{waited_msec}"/>
      </Parallel>
      <!-- Smooth a rising force reading: 10, 20, ... 60 N, averaged over the last 3. -->
      <Repeat num_cycles="6">
        <Sequence>
          <Script code="i += 1; force_n := i * 10.0"/>
          <MovingAverage value="{force_n}" window="3" average="{force_avg_n}" samples="{samples}"/>
        </Sequence>
      </Repeat>
      <!-- A condition that never holds: WaitUntil fails after its timeout. -->
      <Fallback>
        <WaitUntil name="wait_for_overload" condition="force_avg_n > 100" timeout_msec="30"/>
        <Script code="timed_out := true"/>
      </Fallback>
    </Sequence>
  </BehaviorTree>
</root>
