<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="plan">
  <BehaviorTree ID="plan">
    <Sequence name="plan">
      <Fallback name="1. (navigate kitchen fridge)">
        <AtomsHold name="already done?" atoms="(robot-at fridge) (not (robot-at kitchen))" />
        <Sequence name="do">
          <AtomsHold name="preconditions hold?" atoms="(robot-at kitchen) (not (robot-at fridge))" />
          <RetryUntilSuccessful name="retry ×3" num_attempts="3">
            <Timeout name="within 60 s" msec="60000">
              <Navigate name="(navigate kitchen fridge)" from="kitchen" to="fridge" />
            </Timeout>
          </RetryUntilSuccessful>
        </Sequence>
      </Fallback>
      <Fallback name="2. (open fridge)">
        <AtomsHold name="already done?" atoms="(open fridge)" />
        <Sequence name="do">
          <AtomsHold name="preconditions hold?" atoms="(openable fridge) (not (open fridge)) (robot-at fridge) (hand-empty)" />
          <Fallback name="act or recover">
            <RetryUntilSuccessful name="retry ×3" num_attempts="3">
              <Timeout name="within 90 s" msec="90000">
                <Open name="(open fridge)" c="fridge" />
              </Timeout>
            </RetryUntilSuccessful>
            <Sequence name="recover">
              <Recover name="back to a safe pose" action="(open fridge)" />
              <AtomsHold name="done after all?" atoms="(open fridge)" />
            </Sequence>
          </Fallback>
        </Sequence>
      </Fallback>
      <Fallback name="3. (take-out apple fridge)">
        <AtomsHold name="already done?" atoms="(holding apple) (not (in apple fridge)) (not (hand-empty))" />
        <Sequence name="do">
          <AtomsHold name="preconditions hold?" atoms="(in apple fridge) (open fridge) (robot-at fridge) (hand-empty)" />
          <Fallback name="act or recover">
            <RetryUntilSuccessful name="retry ×3" num_attempts="3">
              <Timeout name="within 90 s" msec="90000">
                <TakeOut name="(take-out apple fridge)" o="apple" c="fridge" />
              </Timeout>
            </RetryUntilSuccessful>
            <Sequence name="recover">
              <Recover name="back to a safe pose" action="(take-out apple fridge)" />
              <AtomsHold name="done after all?" atoms="(holding apple) (not (in apple fridge)) (not (hand-empty))" />
            </Sequence>
          </Fallback>
        </Sequence>
      </Fallback>
      <Fallback name="4. (navigate fridge counter)">
        <AtomsHold name="already done?" atoms="(robot-at counter) (not (robot-at fridge))" />
        <Sequence name="do">
          <AtomsHold name="preconditions hold?" atoms="(robot-at fridge) (not (robot-at counter))" />
          <RetryUntilSuccessful name="retry ×3" num_attempts="3">
            <Timeout name="within 60 s" msec="60000">
              <Navigate name="(navigate fridge counter)" from="fridge" to="counter" />
            </Timeout>
          </RetryUntilSuccessful>
        </Sequence>
      </Fallback>
      <Fallback name="5. (put-in-vessel apple bowl counter)">
        <AtomsHold name="already done?" atoms="(in apple bowl) (hand-empty) (not (holding apple))" />
        <Sequence name="do">
          <AtomsHold name="preconditions hold?" atoms="(holding apple) (on bowl counter) (robot-at counter)" />
          <Fallback name="act or recover">
            <RetryUntilSuccessful name="retry ×3" num_attempts="3">
              <Timeout name="within 90 s" msec="90000">
                <PutInVessel name="(put-in-vessel apple bowl counter)" o="apple" v="bowl" s="counter" />
              </Timeout>
            </RetryUntilSuccessful>
            <Sequence name="recover">
              <Recover name="back to a safe pose" action="(put-in-vessel apple bowl counter)" />
              <AtomsHold name="done after all?" atoms="(in apple bowl) (hand-empty) (not (holding apple))" />
            </Sequence>
          </Fallback>
        </Sequence>
      </Fallback>
      <Fallback name="6. (navigate counter fridge)">
        <AtomsHold name="already done?" atoms="(robot-at fridge) (not (robot-at counter))" />
        <Sequence name="do">
          <AtomsHold name="preconditions hold?" atoms="(robot-at counter) (not (robot-at fridge))" />
          <RetryUntilSuccessful name="retry ×3" num_attempts="3">
            <Timeout name="within 60 s" msec="60000">
              <Navigate name="(navigate counter fridge)" from="counter" to="fridge" />
            </Timeout>
          </RetryUntilSuccessful>
        </Sequence>
      </Fallback>
      <Fallback name="7. (close fridge)">
        <AtomsHold name="already done?" atoms="(not (open fridge))" />
        <Sequence name="do">
          <AtomsHold name="preconditions hold?" atoms="(openable fridge) (open fridge) (robot-at fridge) (hand-empty)" />
          <Fallback name="act or recover">
            <RetryUntilSuccessful name="retry ×3" num_attempts="3">
              <Timeout name="within 90 s" msec="90000">
                <Close name="(close fridge)" c="fridge" />
              </Timeout>
            </RetryUntilSuccessful>
            <Sequence name="recover">
              <Recover name="back to a safe pose" action="(close fridge)" />
              <AtomsHold name="done after all?" atoms="(not (open fridge))" />
            </Sequence>
          </Fallback>
        </Sequence>
      </Fallback>
      <Fallback name="8. (navigate fridge counter)">
        <AtomsHold name="already done?" atoms="(robot-at counter) (not (robot-at fridge))" />
        <Sequence name="do">
          <AtomsHold name="preconditions hold?" atoms="(robot-at fridge) (not (robot-at counter))" />
          <RetryUntilSuccessful name="retry ×3" num_attempts="3">
            <Timeout name="within 60 s" msec="60000">
              <Navigate name="(navigate fridge counter)" from="fridge" to="counter" />
            </Timeout>
          </RetryUntilSuccessful>
        </Sequence>
      </Fallback>
      <Fallback name="9. (pick bowl counter)">
        <AtomsHold name="already done?" atoms="(holding bowl) (not (on bowl counter)) (not (hand-empty))" />
        <Sequence name="do">
          <AtomsHold name="preconditions hold?" atoms="(on bowl counter) (robot-at counter) (hand-empty)" />
          <Fallback name="act or recover">
            <RetryUntilSuccessful name="retry ×3" num_attempts="3">
              <Timeout name="within 90 s" msec="90000">
                <Pick name="(pick bowl counter)" o="bowl" s="counter" />
              </Timeout>
            </RetryUntilSuccessful>
            <Sequence name="recover">
              <Recover name="back to a safe pose" action="(pick bowl counter)" />
              <AtomsHold name="done after all?" atoms="(holding bowl) (not (on bowl counter)) (not (hand-empty))" />
            </Sequence>
          </Fallback>
        </Sequence>
      </Fallback>
      <Fallback name="10. (navigate counter table)">
        <AtomsHold name="already done?" atoms="(robot-at table) (not (robot-at counter))" />
        <Sequence name="do">
          <AtomsHold name="preconditions hold?" atoms="(robot-at counter) (not (robot-at table))" />
          <RetryUntilSuccessful name="retry ×3" num_attempts="3">
            <Timeout name="within 60 s" msec="60000">
              <Navigate name="(navigate counter table)" from="counter" to="table" />
            </Timeout>
          </RetryUntilSuccessful>
        </Sequence>
      </Fallback>
      <Fallback name="11. (place bowl table)">
        <AtomsHold name="already done?" atoms="(on bowl table) (hand-empty) (not (holding bowl))" />
        <Sequence name="do">
          <AtomsHold name="preconditions hold?" atoms="(holding bowl) (robot-at table)" />
          <Fallback name="act or recover">
            <RetryUntilSuccessful name="retry ×3" num_attempts="3">
              <Timeout name="within 90 s" msec="90000">
                <Place name="(place bowl table)" o="bowl" s="table" />
              </Timeout>
            </RetryUntilSuccessful>
            <Sequence name="recover">
              <Recover name="back to a safe pose" action="(place bowl table)" />
              <AtomsHold name="done after all?" atoms="(on bowl table) (hand-empty) (not (holding bowl))" />
            </Sequence>
          </Fallback>
        </Sequence>
      </Fallback>
    </Sequence>
  </BehaviorTree>
  <TreeNodesModel>
    <Condition ID="AtomsHold">
      <input_port name="atoms" type="std::string">PDDL literals that must all hold in the observed state</input_port>
    </Condition>
    <Action ID="Close">
      <input_port name="c" type="std::string">argument 1 of the PDDL action close</input_port>
    </Action>
    <Action ID="Navigate">
      <input_port name="from" type="std::string">argument 1 of the PDDL action navigate</input_port>
      <input_port name="to" type="std::string">argument 2 of the PDDL action navigate</input_port>
    </Action>
    <Action ID="Open">
      <input_port name="c" type="std::string">argument 1 of the PDDL action open</input_port>
    </Action>
    <Action ID="Pick">
      <input_port name="o" type="std::string">argument 1 of the PDDL action pick</input_port>
      <input_port name="s" type="std::string">argument 2 of the PDDL action pick</input_port>
    </Action>
    <Action ID="Place">
      <input_port name="o" type="std::string">argument 1 of the PDDL action place</input_port>
      <input_port name="s" type="std::string">argument 2 of the PDDL action place</input_port>
    </Action>
    <Action ID="PutInVessel">
      <input_port name="o" type="std::string">argument 1 of the PDDL action put-in-vessel</input_port>
      <input_port name="v" type="std::string">argument 2 of the PDDL action put-in-vessel</input_port>
      <input_port name="s" type="std::string">argument 3 of the PDDL action put-in-vessel</input_port>
    </Action>
    <Action ID="Recover">
      <input_port name="action" type="std::string">the plan step that failed every attempt, in PDDL</input_port>
    </Action>
    <Action ID="TakeOut">
      <input_port name="o" type="std::string">argument 1 of the PDDL action take-out</input_port>
      <input_port name="c" type="std::string">argument 2 of the PDDL action take-out</input_port>
    </Action>
  </TreeNodesModel>
</root>
