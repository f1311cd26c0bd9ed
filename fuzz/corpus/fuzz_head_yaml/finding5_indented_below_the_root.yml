%YAML:1.0
---
#eA
  ight: ÿÿÿÿ
- X-se.0
- VIS-o