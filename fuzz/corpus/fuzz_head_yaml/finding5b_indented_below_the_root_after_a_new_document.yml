%YAML:1.0
---
#eA
  ight: ÿ%YAML:1.0
---
#ÿÿÿ
- X-se.ÿÿÿ
- X-se.0
- VIS-o