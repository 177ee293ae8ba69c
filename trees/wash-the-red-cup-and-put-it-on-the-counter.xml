<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="plan">
  <BehaviorTree ID="plan">
    <Sequence name="plan">
      <Fallback name="1. (navigate kitchen counter)">
        <AtomsHold name="already done?" atoms="(robot-at counter) (not (robot-at kitchen))" />
        <Sequence name="do">
          <AtomsHold name="preconditions hold?" atoms="(robot-at kitchen) (not (robot-at counter))" />
          <RetryUntilSuccessful name="retry ×3" num_attempts="3">
            <Timeout name="within 60 s" msec="60000">
              <Navigate name="(navigate kitchen counter)" from="kitchen" to="counter" />
            </Timeout>
          </RetryUntilSuccessful>
        </Sequence>
      </Fallback>
      <Fallback name="2. (pick red_cup counter)">
        <AtomsHold name="already done?" atoms="(holding red_cup) (not (on red_cup counter)) (not (hand-empty))" />
        <Sequence name="do">
          <AtomsHold name="preconditions hold?" atoms="(on red_cup counter) (robot-at counter) (hand-empty)" />
          <Fallback name="act or recover">
            <RetryUntilSuccessful name="retry ×3" num_attempts="3">
              <Timeout name="within 90 s" msec="90000">
                <Pick name="(pick red_cup counter)" o="red_cup" s="counter" />
              </Timeout>
            </RetryUntilSuccessful>
            <Sequence name="recover">
              <Recover name="back to a safe pose" action="(pick red_cup counter)" />
              <AtomsHold name="done after all?" atoms="(holding red_cup) (not (on red_cup counter)) (not (hand-empty))" />
            </Sequence>
          </Fallback>
        </Sequence>
      </Fallback>
      <Fallback name="3. (navigate counter sink)">
        <AtomsHold name="already done?" atoms="(robot-at sink) (not (robot-at counter))" />
        <Sequence name="do">
          <AtomsHold name="preconditions hold?" atoms="(robot-at counter) (not (robot-at sink))" />
          <RetryUntilSuccessful name="retry ×3" num_attempts="3">
            <Timeout name="within 60 s" msec="60000">
              <Navigate name="(navigate counter sink)" from="counter" to="sink" />
            </Timeout>
          </RetryUntilSuccessful>
        </Sequence>
      </Fallback>
      <Fallback name="4. (put-in red_cup sink)">
        <AtomsHold name="already done?" atoms="(in red_cup sink) (hand-empty) (not (holding red_cup))" />
        <Sequence name="do">
          <AtomsHold name="preconditions hold?" atoms="(holding red_cup) (open sink) (robot-at sink)" />
          <Fallback name="act or recover">
            <RetryUntilSuccessful name="retry ×3" num_attempts="3">
              <Timeout name="within 90 s" msec="90000">
                <PutIn name="(put-in red_cup sink)" o="red_cup" c="sink" />
              </Timeout>
            </RetryUntilSuccessful>
            <Sequence name="recover">
              <Recover name="back to a safe pose" action="(put-in red_cup sink)" />
              <AtomsHold name="done after all?" atoms="(in red_cup sink) (hand-empty) (not (holding red_cup))" />
            </Sequence>
          </Fallback>
        </Sequence>
      </Fallback>
      <Fallback name="5. (rinse red_cup sink faucet)">
        <AtomsHold name="already done?" atoms="(clean red_cup)" />
        <Sequence name="do">
          <AtomsHold name="preconditions hold?" atoms="(in red_cup sink) (faucet-at faucet sink) (robot-at sink) (hand-empty)" />
          <Fallback name="act or recover">
            <RetryUntilSuccessful name="retry ×3" num_attempts="3">
              <Timeout name="within 120 s" msec="120000">
                <Rinse name="(rinse red_cup sink faucet)" o="red_cup" c="sink" f="faucet" />
              </Timeout>
            </RetryUntilSuccessful>
            <Sequence name="recover">
              <Recover name="back to a safe pose" action="(rinse red_cup sink faucet)" />
              <AtomsHold name="done after all?" atoms="(clean red_cup)" />
            </Sequence>
          </Fallback>
        </Sequence>
      </Fallback>
      <Fallback name="6. (take-out red_cup sink)">
        <AtomsHold name="already done?" atoms="(holding red_cup) (not (in red_cup sink)) (not (hand-empty))" />
        <Sequence name="do">
          <AtomsHold name="preconditions hold?" atoms="(in red_cup sink) (open sink) (robot-at sink) (hand-empty)" />
          <Fallback name="act or recover">
            <RetryUntilSuccessful name="retry ×3" num_attempts="3">
              <Timeout name="within 90 s" msec="90000">
                <TakeOut name="(take-out red_cup sink)" o="red_cup" c="sink" />
              </Timeout>
            </RetryUntilSuccessful>
            <Sequence name="recover">
              <Recover name="back to a safe pose" action="(take-out red_cup sink)" />
              <AtomsHold name="done after all?" atoms="(holding red_cup) (not (in red_cup sink)) (not (hand-empty))" />
            </Sequence>
          </Fallback>
        </Sequence>
      </Fallback>
      <Fallback name="7. (navigate sink counter)">
        <AtomsHold name="already done?" atoms="(robot-at counter) (not (robot-at sink))" />
        <Sequence name="do">
          <AtomsHold name="preconditions hold?" atoms="(robot-at sink) (not (robot-at counter))" />
          <RetryUntilSuccessful name="retry ×3" num_attempts="3">
            <Timeout name="within 60 s" msec="60000">
              <Navigate name="(navigate sink counter)" from="sink" to="counter" />
            </Timeout>
          </RetryUntilSuccessful>
        </Sequence>
      </Fallback>
      <Fallback name="8. (place red_cup counter)">
        <AtomsHold name="already done?" atoms="(on red_cup counter) (hand-empty) (not (holding red_cup))" />
        <Sequence name="do">
          <AtomsHold name="preconditions hold?" atoms="(holding red_cup) (robot-at counter)" />
          <Fallback name="act or recover">
            <RetryUntilSuccessful name="retry ×3" num_attempts="3">
              <Timeout name="within 90 s" msec="90000">
                <Place name="(place red_cup counter)" o="red_cup" s="counter" />
              </Timeout>
            </RetryUntilSuccessful>
            <Sequence name="recover">
              <Recover name="back to a safe pose" action="(place red_cup counter)" />
              <AtomsHold name="done after all?" atoms="(on red_cup counter) (hand-empty) (not (holding red_cup))" />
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
    <Action ID="Navigate">
      <input_port name="from" type="std::string">argument 1 of the PDDL action navigate</input_port>
      <input_port name="to" type="std::string">argument 2 of the PDDL action navigate</input_port>
    </Action>
    <Action ID="Pick">
      <input_port name="o" type="std::string">argument 1 of the PDDL action pick</input_port>
      <input_port name="s" type="std::string">argument 2 of the PDDL action pick</input_port>
    </Action>
    <Action ID="Place">
      <input_port name="o" type="std::string">argument 1 of the PDDL action place</input_port>
      <input_port name="s" type="std::string">argument 2 of the PDDL action place</input_port>
    </Action>
    <Action ID="PutIn">
      <input_port name="o" type="std::string">argument 1 of the PDDL action put-in</input_port>
      <input_port name="c" type="std::string">argument 2 of the PDDL action put-in</input_port>
    </Action>
    <Action ID="Recover">
      <input_port name="action" type="std::string">the plan step that failed every attempt, in PDDL</input_port>
    </Action>
    <Action ID="Rinse">
      <input_port name="o" type="std::string">argument 1 of the PDDL action rinse</input_port>
      <input_port name="c" type="std::string">argument 2 of the PDDL action rinse</input_port>
      <input_port name="f" type="std::string">argument 3 of the PDDL action rinse</input_port>
    </Action>
    <Action ID="TakeOut">
      <input_port name="o" type="std::string">argument 1 of the PDDL action take-out</input_port>
      <input_port name="c" type="std::string">argument 2 of the PDDL action take-out</input_port>
    </Action>
  </TreeNodesModel>
</root>
