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
      <Fallback name="4. (navigate fridge user)">
        <AtomsHold name="already done?" atoms="(robot-at user) (not (robot-at fridge))" />
        <Sequence name="do">
          <AtomsHold name="preconditions hold?" atoms="(robot-at fridge) (not (robot-at user))" />
          <RetryUntilSuccessful name="retry ×3" num_attempts="3">
            <Timeout name="within 60 s" msec="60000">
              <Navigate name="(navigate fridge user)" from="fridge" to="user" />
            </Timeout>
          </RetryUntilSuccessful>
        </Sequence>
      </Fallback>
      <Fallback name="5. (hand-over apple)">
        <AtomsHold name="already done?" atoms="(delivered apple) (hand-empty) (not (holding apple))" />
        <Sequence name="do">
          <AtomsHold name="preconditions hold?" atoms="(holding apple) (robot-at user)" />
          <Fallback name="act or recover">
            <RetryUntilSuccessful name="retry ×3" num_attempts="3">
              <Timeout name="within 90 s" msec="90000">
                <HandOver name="(hand-over apple)" o="apple" />
              </Timeout>
            </RetryUntilSuccessful>
            <Sequence name="recover">
              <Recover name="back to a safe pose" action="(hand-over apple)" />
              <AtomsHold name="done after all?" atoms="(delivered apple) (hand-empty) (not (holding apple))" />
            </Sequence>
          </Fallback>
        </Sequence>
      </Fallback>
      <Fallback name="6. (navigate user sofa)">
        <AtomsHold name="already done?" atoms="(robot-at sofa) (not (robot-at user))" />
        <Sequence name="do">
          <AtomsHold name="preconditions hold?" atoms="(robot-at user) (not (robot-at sofa))" />
          <RetryUntilSuccessful name="retry ×3" num_attempts="3">
            <Timeout name="within 60 s" msec="60000">
              <Navigate name="(navigate user sofa)" from="user" to="sofa" />
            </Timeout>
          </RetryUntilSuccessful>
        </Sequence>
      </Fallback>
      <Fallback name="7. (pick ball sofa)">
        <AtomsHold name="already done?" atoms="(holding ball) (not (on ball sofa)) (not (hand-empty))" />
        <Sequence name="do">
          <AtomsHold name="preconditions hold?" atoms="(on ball sofa) (robot-at sofa) (hand-empty)" />
          <Fallback name="act or recover">
            <RetryUntilSuccessful name="retry ×3" num_attempts="3">
              <Timeout name="within 90 s" msec="90000">
                <Pick name="(pick ball sofa)" o="ball" s="sofa" />
              </Timeout>
            </RetryUntilSuccessful>
            <Sequence name="recover">
              <Recover name="back to a safe pose" action="(pick ball sofa)" />
              <AtomsHold name="done after all?" atoms="(holding ball) (not (on ball sofa)) (not (hand-empty))" />
            </Sequence>
          </Fallback>
        </Sequence>
      </Fallback>
      <Fallback name="8. (navigate sofa user)">
        <AtomsHold name="already done?" atoms="(robot-at user) (not (robot-at sofa))" />
        <Sequence name="do">
          <AtomsHold name="preconditions hold?" atoms="(robot-at sofa) (not (robot-at user))" />
          <RetryUntilSuccessful name="retry ×3" num_attempts="3">
            <Timeout name="within 60 s" msec="60000">
              <Navigate name="(navigate sofa user)" from="sofa" to="user" />
            </Timeout>
          </RetryUntilSuccessful>
        </Sequence>
      </Fallback>
      <Fallback name="9. (hand-over ball)">
        <AtomsHold name="already done?" atoms="(delivered ball) (hand-empty) (not (holding ball))" />
        <Sequence name="do">
          <AtomsHold name="preconditions hold?" atoms="(holding ball) (robot-at user)" />
          <Fallback name="act or recover">
            <RetryUntilSuccessful name="retry ×3" num_attempts="3">
              <Timeout name="within 90 s" msec="90000">
                <HandOver name="(hand-over ball)" o="ball" />
              </Timeout>
            </RetryUntilSuccessful>
            <Sequence name="recover">
              <Recover name="back to a safe pose" action="(hand-over ball)" />
              <AtomsHold name="done after all?" atoms="(delivered ball) (hand-empty) (not (holding ball))" />
            </Sequence>
          </Fallback>
        </Sequence>
      </Fallback>
      <Fallback name="10. (navigate user fridge)">
        <AtomsHold name="already done?" atoms="(robot-at fridge) (not (robot-at user))" />
        <Sequence name="do">
          <AtomsHold name="preconditions hold?" atoms="(robot-at user) (not (robot-at fridge))" />
          <RetryUntilSuccessful name="retry ×3" num_attempts="3">
            <Timeout name="within 60 s" msec="60000">
              <Navigate name="(navigate user fridge)" from="user" to="fridge" />
            </Timeout>
          </RetryUntilSuccessful>
        </Sequence>
      </Fallback>
      <Fallback name="11. (close fridge)">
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
    </Sequence>
  </BehaviorTree>
  <TreeNodesModel>
    <Condition ID="AtomsHold">
      <input_port name="atoms" type="std::string">PDDL literals that must all hold in the observed state</input_port>
    </Condition>
    <Action ID="Close">
      <input_port name="c" type="std::string">argument 1 of the PDDL action close</input_port>
    </Action>
    <Action ID="HandOver">
      <input_port name="o" type="std::string">argument 1 of the PDDL action hand-over</input_port>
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
    <Action ID="Recover">
      <input_port name="action" type="std::string">the plan step that failed every attempt, in PDDL</input_port>
    </Action>
    <Action ID="TakeOut">
      <input_port name="o" type="std::string">argument 1 of the PDDL action take-out</input_port>
      <input_port name="c" type="std::string">argument 2 of the PDDL action take-out</input_port>
    </Action>
  </TreeNodesModel>
</root>
