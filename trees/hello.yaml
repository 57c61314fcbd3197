# yaml-language-server: $schema=../docs/schemas/tree.schema.json
BTCPP_format: 4
main_tree_to_execute: Hello
trees:
  Hello:
    Sequence:
      name: hello
      children:
        - Script: {code: "count := 0; greeting := 'hello'"}
        - Repeat:
            num_cycles: 3
            children:
              - Sequence:
                  - Sleep: {msec: 100}
                  - Script: {code: "count += 1"}
        - SubTree: {ID: Greet, who: world, message: "{greeting}"}
  Greet:
    Script: {code: "message := message .. ', ' .. who"}
