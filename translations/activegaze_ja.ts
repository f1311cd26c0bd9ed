<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="ja_JP">
<context>
    <name>Parameters</name>
    <message>
        <source>Steady gaze</source>
        <translation>視線の安定</translation>
    </message>
    <message>
        <source>Window t0</source>
        <translation>窓 t0</translation>
    </message>
    <message>
        <source>Yaw threshold</source>
        <translation>ヨーのしきい値</translation>
    </message>
    <message>
        <source>Pitch threshold</source>
        <translation>ピッチのしきい値</translation>
    </message>
    <message>
        <source>Zero-disparity filter</source>
        <translation>ゼロ視差フィルター</translation>
    </message>
    <message>
        <source>Fovea radius at 320 px</source>
        <translation>中心窩半径 (幅 320 px 時)</translation>
    </message>
    <message>
        <source>Search</source>
        <translation>探索</translation>
    </message>
    <message>
        <source>Stepping search from</source>
        <translation>ステップ探索の開始</translation>
    </message>
    <message>
        <source>Stepping search to</source>
        <translation>ステップ探索の終了</translation>
    </message>
    <message>
        <source>Step along the line</source>
        <translation>視線方向の刻み</translation>
    </message>
    <message>
        <source>Fast search from</source>
        <translation>高速探索の開始</translation>
    </message>
    <message>
        <source>Fast search to</source>
        <translation>高速探索の終了</translation>
    </message>
    <message>
        <source>Show the object for</source>
        <translation>対象物の提示時間</translation>
    </message>
    <message>
        <source>Settle timeout</source>
        <translation>整定タイムアウト</translation>
    </message>
    <message>
        <source>Control</source>
        <translation>制御</translation>
    </message>
    <message>
        <source>Watchdog</source>
        <translation>ウォッチドッグ</translation>
    </message>
    <message>
        <source>Joint limit margin</source>
        <translation>関節限界の余裕</translation>
    </message>
    <message>
        <source>Attention</source>
        <translation>注意獲得</translation>
    </message>
    <message>
        <source>Attention after</source>
        <translation>注意獲得までの時間</translation>
    </message>
    <message>
        <source>Person lost after</source>
        <translation>人物消失の判定時間</translation>
    </message>
    <message>
        <source>Particle noise w at 320 px</source>
        <translation>粒子ノイズ w(320 px 時)</translation>
    </message>
    <message>
        <source>Presence threshold p_o</source>
        <translation>存在しきい値 p_o</translation>
    </message>
    <message>
        <source>Keep tracking down to p_o</source>
        <translation>追跡継続の下限 p_o</translation>
    </message>
    <message>
        <source>Ego-motion gain k_v</source>
        <translation>自己運動補償ゲイン k_v</translation>
    </message>
    <message>
        <source>Pan/tilt gain</source>
        <translation>パン/チルトゲイン</translation>
    </message>
    <message>
        <source>Aim ahead by</source>
        <translation>先読み時間</translation>
    </message>
    <message>
        <source>Kalman process noise</source>
        <translation>カルマン過程ノイズ</translation>
    </message>
    <message>
        <source>Same fixation within</source>
        <translation>同じ注視とみなす範囲</translation>
    </message>
    <message>
        <source>Still skin is background from p_s</source>
        <translation>静止した肌を背景とみなす p_s の下限</translation>
    </message>
</context>
<context>
    <name>ag::AttentionPlot</name>
    <message>
        <source>Attention: p_o of the particle filters</source>
        <translation>注意獲得: パーティクルフィルタの p_o</translation>
    </message>
    <message>
        <source>time (s)</source>
        <translation>時間 (秒)</translation>
    </message>
    <message>
        <source>p_o</source>
        <translation>p_o</translation>
    </message>
    <message>
        <source>left</source>
        <translation>左</translation>
    </message>
    <message>
        <source>right</source>
        <translation>右</translation>
    </message>
    <message>
        <source>threshold</source>
        <translation>しきい値</translation>
    </message>
    <message>
        <source>tracking</source>
        <translation>追跡中</translation>
    </message>
</context>
<context>
    <name>ag::BehaviourPanel</name>
    <message>
        <source>Idle</source>
        <translation>待機</translation>
    </message>
    <message>
        <source>Tracking the head</source>
        <translation>頭部を追跡中</translation>
    </message>
    <message>
        <source>Waiting for a steady gaze</source>
        <translation>視線の安定を待機中</translation>
    </message>
    <message>
        <source>Moving to the gaze line</source>
        <translation>視線へ移動中</translation>
    </message>
    <message>
        <source>Searching the gaze line</source>
        <translation>視線に沿って探索中</translation>
    </message>
    <message>
        <source>Showing the object</source>
        <translation>対象物を提示中</translation>
    </message>
    <message>
        <source>Returning to the face</source>
        <translation>顔に戻っています</translation>
    </message>
    <message>
        <source>state: %1</source>
        <translation>状態: %1</translation>
    </message>
    <message>
        <source>steady gaze</source>
        <translation>視線が安定</translation>
    </message>
    <message>
        <source>gaze no longer steady</source>
        <translation>視線が不安定に</translation>
    </message>
    <message>
        <source>motion onset</source>
        <translation>動作開始</translation>
    </message>
    <message>
        <source>motion done</source>
        <translation>動作完了</translation>
    </message>
    <message>
        <source>search started</source>
        <translation>探索開始</translation>
    </message>
    <message>
        <source>object found</source>
        <translation>対象物を発見</translation>
    </message>
    <message>
        <source>joint limit</source>
        <translation>関節の限界</translation>
    </message>
    <message>
        <source>watchdog: holding</source>
        <translation>ウォッチドッグ: 位置を保持</translation>
    </message>
    <message>
        <source>settle timeout</source>
        <translation>整定タイムアウト</translation>
    </message>
    <message>
        <source>manual control</source>
        <translation>手動操作</translation>
    </message>
    <message>
        <source>behaviour in control</source>
        <translation>行動制御に復帰</translation>
    </message>
    <message>
        <source>motors stopped</source>
        <translation>モーター停止</translation>
    </message>
    <message>
        <source>error</source>
        <translation>エラー</translation>
    </message>
    <message>
        <source>t (s)</source>
        <translation>t (秒)</translation>
    </message>
    <message>
        <source>event</source>
        <translation>イベント</translation>
    </message>
    <message>
        <source>detail</source>
        <translation>詳細</translation>
    </message>
    <message>
        <source>Gaining attention</source>
        <translation>注意を向けています</translation>
    </message>
    <message>
        <source>Tracking the person</source>
        <translation>人物を追跡中</translation>
    </message>
    <message>
        <source>attention: a person</source>
        <translation>注意: 人物を検出</translation>
    </message>
    <message>
        <source>person lost</source>
        <translation>人物を見失いました</translation>
    </message>
    <message>
        <source>gaze measurements lost</source>
        <translation>視線計測が途絶えました</translation>
    </message>
    <message>
        <source>search skipped</source>
        <translation>探索を省略</translation>
    </message>
    <message>
        <source>candidates checked</source>
        <translation>候補を確認</translation>
    </message>
    <message>
        <source>motors disconnected</source>
        <translation>モーター切断</translation>
    </message>
    <message>
        <source>motor fault</source>
        <translation>モーター故障</translation>
    </message>
    <message>
        <source>motors answering again</source>
        <translation>モーターが再び応答</translation>
    </message>
    <message>
        <source>motors reconnected</source>
        <translation>モーター再接続</translation>
    </message>
    <message>
        <source>reconnecting failed</source>
        <translation>再接続に失敗</translation>
    </message>
    <message>
        <source>torque on</source>
        <translation>トルクオン</translation>
    </message>
    <message>
        <source>torque off</source>
        <translation>トルクオフ</translation>
    </message>
    <message>
        <source>torque switch failed</source>
        <translation>トルク切替に失敗</translation>
    </message>
</context>
<context>
    <name>ag::DeviceDialog</name>
    <message>
        <source>Refresh</source>
        <translation>更新</translation>
    </message>
    <message>
        <source>Ping servos</source>
        <translation>サーボにping</translation>
    </message>
    <message>
        <source>Move zoom</source>
        <translation>ズームを動かす</translation>
    </message>
    <message>
        <source>Grab frame</source>
        <translation>フレーム取得</translation>
    </message>
    <message>
        <source>Devices</source>
        <translation>デバイス</translation>
    </message>
    <message>
        <source>/dev/ttyUSB0, or an emulator&apos;s link</source>
        <translation>/dev/ttyUSB0、またはエミュレータのリンク</translation>
    </message>
    <message>
        <source>/dev/video0, a device index, or a video file</source>
        <translation>/dev/video0、デバイス番号、または動画ファイル</translation>
    </message>
    <message>
        <source>Serial ports (servos, zoom camera)</source>
        <translation>シリアルポート（サーボ、ズームカメラ）</translation>
    </message>
    <message>
        <source>Port</source>
        <translation>ポート</translation>
    </message>
    <message>
        <source>Servo baud rate</source>
        <translation>サーボのボーレート</translation>
    </message>
    <message>
        <source>Servo IDs</source>
        <translation>サーボID</translation>
    </message>
    <message>
        <source>Zoom baud rate</source>
        <translation>ズームのボーレート</translation>
    </message>
    <message>
        <source>Cameras</source>
        <translation>カメラ</translation>
    </message>
    <message>
        <source>Servo IDs: a list such as 1,2,3,4</source>
        <translation>サーボID：1,2,3,4 のようなリスト</translation>
    </message>
    <message>
        <source>ping servos %1 on %2 at %3 baud</source>
        <translation>%2 の %3 ボーでサーボ %1 にping</translation>
    </message>
    <message>
        <source>move the zoom on %1 at %2 baud</source>
        <translation>%1 の %2 ボーでズームを動かす</translation>
    </message>
    <message>
        <source>grab a frame from %1</source>
        <translation>%1 からフレームを取得</translation>
    </message>
    <message numerus="yes">
        <source>%n serial port(s) and</source>
        <translation>
            <numerusform>シリアルポート %n 個と</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n camera(s) found</source>
        <translation>
            <numerusform>カメラ %n 台が見つかりました</numerusform>
        </translation>
    </message>
    <message>
        <source>OK</source>
        <translation>OK</translation>
    </message>
    <message>
        <source>FAILED</source>
        <translation>失敗</translation>
    </message>
</context>
<context>
    <name>ag::FaceModelDialog</name>
    <message>
        <source>Right eye, outer corner</source>
        <translation>右目の目尻</translation>
    </message>
    <message>
        <source>Right eye, inner corner</source>
        <translation>右目の目頭</translation>
    </message>
    <message>
        <source>Left eye, inner corner</source>
        <translation>左目の目頭</translation>
    </message>
    <message>
        <source>Left eye, outer corner</source>
        <translation>左目の目尻</translation>
    </message>
    <message>
        <source>Mouth, right corner</source>
        <translation>口の右端</translation>
    </message>
    <message>
        <source>Mouth, left corner</source>
        <translation>口の左端</translation>
    </message>
    <message>
        <source>Save face model</source>
        <translation>顔モデルを保存</translation>
    </message>
    <message>
        <source>Face models (*.yml *.yaml)</source>
        <translation>顔モデル (*.yml *.yaml)</translation>
    </message>
    <message>
        <source>correlation %1</source>
        <translation>相関 %1</translation>
    </message>
    <message>
        <source>no stereo match</source>
        <translation>ステレオ対応なし</translation>
    </message>
    <message>
        <source>%1 of 6 features placed</source>
        <translation>6 個中 %1 個の特徴点を配置</translation>
    </message>
    <message>
        <source>Place all six features first.</source>
        <translation>先に 6 個の特徴点をすべて配置してください。</translation>
    </message>
    <message>
        <source>The model could not be built: %1</source>
        <translation>モデルを作成できません: %1</translation>
    </message>
    <message>
        <source>The model could not be saved: %1</source>
        <translation>モデルを保存できません: %1</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>%1 を保存しました</translation>
    </message>
    <message>
        <source>Face model</source>
        <translation>顔モデル</translation>
    </message>
    <message>
        <source>Click each feature in the left image (drag a point to adjust it). The right image shows its stereo match and correlation.</source>
        <translation>左画像で各特徴点をクリックしてください (点をドラッグして調整できます)。右画像にステレオ対応と相関が表示されます。</translation>
    </message>
    <message>
        <source>Save...</source>
        <translation>保存...</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>閉じる</translation>
    </message>
</context>
<context>
    <name>ag::ImageView</name>
    <message>
        <source>No image</source>
        <translation>画像なし</translation>
    </message>
</context>
<context>
    <name>ag::LogPanel</name>
    <message>
        <source>Debug and above</source>
        <translation>デバッグ以上</translation>
    </message>
    <message>
        <source>Info and above</source>
        <translation>情報以上</translation>
    </message>
    <message>
        <source>Warnings and errors</source>
        <translation>警告とエラー</translation>
    </message>
    <message>
        <source>Errors only</source>
        <translation>エラーのみ</translation>
    </message>
</context>
<context>
    <name>ag::MainWindow</name>
    <message>
        <source>Open a scenario</source>
        <translation>シナリオを開く</translation>
    </message>
    <message>
        <source>Scenarios (*.json)</source>
        <translation>シナリオ (*.json)</translation>
    </message>
    <message>
        <source>Open a recording</source>
        <translation>記録を開く</translation>
    </message>
    <message>
        <source>Loading %1 ...</source>
        <translation>%1 を読み込み中 ...</translation>
    </message>
    <message>
        <source>Cannot open</source>
        <translation>開けません</translation>
    </message>
    <message>
        <source>%1 could not be opened:
%2</source>
        <translation>%1 を開けませんでした:
%2</translation>
    </message>
    <message>
        <source>Run stopped</source>
        <translation>実行停止</translation>
    </message>
    <message>
        <source>The run stopped with an error; the motors were stopped.
%1</source>
        <translation>エラーにより実行が停止し、モーターを停止しました。
%1</translation>
    </message>
    <message>
        <source>Cameras</source>
        <translation>カメラ</translation>
    </message>
    <message>
        <source>Two device numbers (0,1), two video files (left.avi,right.avi),
or one side-by-side stream (a file or a device number):</source>
        <translation>デバイス番号 2 つ (0,1)、動画ファイル 2 つ (left.avi,right.avi)、
またはサイドバイサイドのストリーム 1 つ (ファイルかデバイス番号):</translation>
    </message>
    <message>
        <source>loading</source>
        <translation>読み込み中</translation>
    </message>
    <message>
        <source>no run</source>
        <translation>実行なし</translation>
    </message>
    <message>
        <source>paused</source>
        <translation>一時停止中</translation>
    </message>
    <message>
        <source>running</source>
        <translation>実行中</translation>
    </message>
    <message>
        <source>ended</source>
        <translation>終了</translation>
    </message>
    <message>
        <source>failed</source>
        <translation>失敗</translation>
    </message>
    <message>
        <source>ActiveGaze</source>
        <translation>ActiveGaze</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>開始</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>一時停止</translation>
    </message>
    <message>
        <source>Step</source>
        <translation>1 コマ</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>停止</translation>
    </message>
    <message>
        <source>Run (F5)</source>
        <translation>実行 (F5)</translation>
    </message>
    <message>
        <source>Pause between frames (F6)</source>
        <translation>フレームの間で一時停止 (F6)</translation>
    </message>
    <message>
        <source>One frame (F10)</source>
        <translation>1 フレーム進める (F10)</translation>
    </message>
    <message>
        <source>Stop the motors and pause (Esc)</source>
        <translation>モーターを停止して一時停止 (Esc)</translation>
    </message>
    <message>
        <source>Open scenario...</source>
        <translation>シナリオを開く...</translation>
    </message>
    <message>
        <source>Open recording...</source>
        <translation>記録を開く...</translation>
    </message>
    <message>
        <source>Cameras...</source>
        <translation>カメラ...</translation>
    </message>
    <message>
        <source>Quit</source>
        <translation>終了</translation>
    </message>
    <message>
        <source>Reset views</source>
        <translation>表示をリセット</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>ファイル(&amp;F)</translation>
    </message>
    <message>
        <source>&amp;Run</source>
        <translation>実行(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>表示(&amp;V)</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>言語(&amp;L)</translation>
    </message>
    <message>
        <source> Source: </source>
        <translation> 入力: </translation>
    </message>
    <message>
        <source> Speed: </source>
        <translation> 速度: </translation>
    </message>
    <message>
        <source>as fast as possible</source>
        <translation>最高速</translation>
    </message>
    <message>
        <source>Scenario file...</source>
        <translation>シナリオファイル...</translation>
    </message>
    <message>
        <source>Recording...</source>
        <translation>記録...</translation>
    </message>
    <message>
        <source>Behaviour</source>
        <translation>行動</translation>
    </message>
    <message>
        <source>Motors</source>
        <translation>モーター</translation>
    </message>
    <message>
        <source>Parameters</source>
        <translation>パラメーター</translation>
    </message>
    <message>
        <source>Log</source>
        <translation>ログ</translation>
    </message>
    <message>
        <source>%1 of %2 s</source>
        <translation>%1 / %2 秒</translation>
    </message>
    <message>
        <source>Steady gaze</source>
        <translation>視線の安定</translation>
    </message>
    <message>
        <source>Attention</source>
        <translation>注意獲得</translation>
    </message>
    <message>
        <source>Face model</source>
        <translation>顔モデル</translation>
    </message>
    <message>
        <source>There is no stereo frame yet.</source>
        <translation>まだステレオ画像がありません。</translation>
    </message>
    <message>
        <source>Face model from this frame...</source>
        <translation>このフレームから顔モデル...</translation>
    </message>
    <message>
        <source>Gaze from the images</source>
        <translation>画像から視線を計測</translation>
    </message>
    <message>
        <source>Track the face and measure the eye gaze in the images instead of using the simulated gaze sensor (reopens the scenario)</source>
        <translation>シミュレートされた視線センサーの代わりに、画像で顔を追跡し視線を計測します（シナリオを開き直します）</translation>
    </message>
    <message>
        <source>Open a head file</source>
        <translation>ヘッドファイルを開く</translation>
    </message>
    <message>
        <source>Head files (*.yml *.yaml)</source>
        <translation>ヘッドファイル (*.yml *.yaml)</translation>
    </message>
    <message>
        <source>motors</source>
        <translation>モーター</translation>
    </message>
    <message>
        <source>zoom</source>
        <translation>ズーム</translation>
    </message>
    <message>
        <source>cameras</source>
        <translation>カメラ</translation>
    </message>
    <message>
        <source>ok</source>
        <translation>正常</translation>
    </message>
    <message>
        <source>Open head...</source>
        <translation>ヘッドを開く...</translation>
    </message>
    <message>
        <source>A live session on a real head: its cameras, motors and zoom</source>
        <translation>実機ヘッドでのライブセッション：カメラ、モーター、ズーム</translation>
    </message>
    <message>
        <source>Devices...</source>
        <translation>デバイス...</translation>
    </message>
    <message numerus="yes">
        <source>%n frame(s) recorded into %1</source>
        <translation>
            <numerusform>%n フレームを %1 に記録</numerusform>
        </translation>
    </message>
    <message>
        <source>Record into a folder</source>
        <translation>フォルダーに記録</translation>
    </message>
    <message>
        <source>Record</source>
        <translation>記録</translation>
    </message>
    <message>
        <source>%1 already holds a recording. Replace it?</source>
        <translation>%1 には既に記録があります。置き換えますか？</translation>
    </message>
    <message>
        <source>Cannot record into %1:
%2</source>
        <translation>%1 に記録できません：
%2</translation>
    </message>
    <message>
        <source>Record the run into a folder (frames, telemetry, gaze); replay it with Open recording...</source>
        <translation>実行をフォルダーに記録（フレーム、テレメトリ、視線）；記録を開く...で再生</translation>
    </message>
</context>
<context>
    <name>ag::MotorPanel</name>
    <message>
        <source>Pan</source>
        <translation>パン</translation>
    </message>
    <message>
        <source>Tilt</source>
        <translation>チルト</translation>
    </message>
    <message>
        <source>Left vergence</source>
        <translation>左輻輳</translation>
    </message>
    <message>
        <source>Right vergence</source>
        <translation>右輻輳</translation>
    </message>
    <message>
        <source>Zoom</source>
        <translation>ズーム</translation>
    </message>
    <message>
        <source>Jog step</source>
        <translation>ジョグ量</translation>
    </message>
    <message>
        <source>Manual control (suspends the behaviour)</source>
        <translation>手動操作 (行動を中断)</translation>
    </message>
    <message>
        <source>Home</source>
        <translation>原点へ</translation>
    </message>
    <message>
        <source>Stop motors</source>
        <translation>モーター停止</translation>
    </message>
    <message>
        <source>Torque on (off: the joints are free to move by hand)</source>
        <translation>トルクオン（オフ：関節を手で動かせる）</translation>
    </message>
    <message>
        <source>Reconnect motors</source>
        <translation>モーターを再接続</translation>
    </message>
</context>
<context>
    <name>ag::NccPlot</name>
    <message>
        <source>Fovea NCC over time</source>
        <translation>中心窩 NCC の時間変化</translation>
    </message>
    <message>
        <source>NCC along the gaze line</source>
        <translation>視線に沿った NCC</translation>
    </message>
    <message>
        <source>time (s)</source>
        <translation>時間 (秒)</translation>
    </message>
    <message>
        <source>NCC</source>
        <translation>NCC</translation>
    </message>
    <message>
        <source>distance from the person (m)</source>
        <translation>人からの距離 (m)</translation>
    </message>
</context>
<context>
    <name>ag::ParameterPanel</name>
    <message>
        <source>Not applied: %1</source>
        <translation>適用されません: %1</translation>
    </message>
    <message>
        <source>Applied; used from the next run.</source>
        <translation>適用しました。次の実行から有効です。</translation>
    </message>
    <message>
        <source>Search method</source>
        <translation>探索方法</translation>
    </message>
    <message>
        <source>fast (score from one stereo pair)</source>
        <translation>高速 (1 組のステレオ画像から評価)</translation>
    </message>
    <message>
        <source>stepping (the paper&apos;s, 7.5 mm steps)</source>
        <translation>ステップ (論文の方法、7.5 mm 刻み)</translation>
    </message>
    <message>
        <source>Apply</source>
        <translation>適用</translation>
    </message>
    <message>
        <source>Restore defaults</source>
        <translation>既定値に戻す</translation>
    </message>
</context>
<context>
    <name>ag::SceneView</name>
    <message>
        <source>Reset view</source>
        <translation>視点をリセット</translation>
    </message>
    <message>
        <source>Back to the default viewpoint (drag to orbit, wheel to zoom)</source>
        <translation>既定の視点に戻す (ドラッグで回転、ホイールでズーム)</translation>
    </message>
</context>
<context>
    <name>ag::SessionController</name>
    <message>
        <source>scenario %1</source>
        <translation>シナリオ %1</translation>
    </message>
    <message>
        <source>recording %1</source>
        <translation>記録 %1</translation>
    </message>
    <message>
        <source>cameras</source>
        <translation>カメラ</translation>
    </message>
    <message>
        <source>head %1</source>
        <translation>ヘッド %1</translation>
    </message>
    <message>
        <source>no session is open</source>
        <translation>セッションが開いていません</translation>
    </message>
    <message>
        <source>already recording into %1</source>
        <translation>既に %1 に記録中</translation>
    </message>
    <message>
        <source>a replay is already a recording; record the scenario or the head itself</source>
        <translation>再生は既に記録です；シナリオかヘッド自体を記録してください</translation>
    </message>
    <message>
        <source>%1 is the scenario of this run; record into another folder</source>
        <translation>%1 はこの実行のシナリオです；別のフォルダーに記録してください</translation>
    </message>
</context>
<context>
    <name>ag::SigmaPlot</name>
    <message>
        <source>Steady gaze: running standard deviations</source>
        <translation>視線の安定: 移動標準偏差</translation>
    </message>
    <message>
        <source>time (s)</source>
        <translation>時間 (秒)</translation>
    </message>
    <message>
        <source>sigma (deg)</source>
        <translation>σ (度)</translation>
    </message>
    <message>
        <source>sigma yaw</source>
        <translation>σ ヨー</translation>
    </message>
    <message>
        <source>sigma pitch</source>
        <translation>σ ピッチ</translation>
    </message>
    <message>
        <source>yaw threshold</source>
        <translation>ヨーしきい値</translation>
    </message>
    <message>
        <source>pitch threshold</source>
        <translation>ピッチしきい値</translation>
    </message>
    <message>
        <source>steady</source>
        <translation>安定</translation>
    </message>
</context>
<context>
    <name>ag::StereoView</name>
    <message>
        <source>Left camera</source>
        <translation>左カメラ</translation>
    </message>
    <message>
        <source>Right camera</source>
        <translation>右カメラ</translation>
    </message>
    <message>
        <source>No frame yet</source>
        <translation>まだフレームがありません</translation>
    </message>
    <message>
        <source>t %1 s  frame %2  pan %3°  tilt %4°  vergence %5° / %6°  zoom %7x  grab %8 ms  behaviour %9 ms</source>
        <translation>t %1 秒  フレーム %2  パン %3°  チルト %4°  輻輳 %5° / %6°  ズーム %7x  取得 %8 ms  行動 %9 ms</translation>
    </message>
    <message>
        <source>Camera images</source>
        <translation>カメラ画像</translation>
    </message>
    <message>
        <source>Skin probability p_s</source>
        <translation>肌色確率 p_s</translation>
    </message>
    <message>
        <source>Motion evidence p_m</source>
        <translation>動き証拠 p_m</translation>
    </message>
    <message>
        <source>What the stereo view shows: the camera images or the attention evidence of each camera</source>
        <translation>ステレオビューの表示内容: カメラ画像、または各カメラの注意獲得の証拠</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>ActiveGaze: the operator GUI for an active stereo head</source>
        <translation>ActiveGaze: 能動ステレオヘッドの操作画面</translation>
    </message>
    <message>
        <source>Run this scenario (JSON).</source>
        <translation>このシナリオを実行 (JSON)。</translation>
    </message>
    <message>
        <source>Replay this recording.</source>
        <translation>この記録を再生。</translation>
    </message>
    <message>
        <source>Save the window here before quitting.</source>
        <translation>終了前にウィンドウをここに保存。</translation>
    </message>
    <message>
        <source>Quit after this many seconds.</source>
        <translation>指定秒数後に終了。</translation>
    </message>
    <message>
        <source>User interface language: en, de, ja, sv.</source>
        <translation>表示言語: en, de, ja, sv。</translation>
    </message>
    <message>
        <source>Simulation speed (1 = real time, 0 = fastest).</source>
        <translation>シミュレーション速度 (1 = 実時間、0 = 最高速)。</translation>
    </message>
    <message>
        <source>--quit-after needs a number of seconds from 0 to 1000000</source>
        <translation>--quit-after には 0 から 1000000 までの秒数が必要です</translation>
    </message>
    <message>
        <source>--speed needs a number from 0 to 100</source>
        <translation>--speed には 0 から 100 までの数値が必要です</translation>
    </message>
    <message>
        <source>no such scenario file: %1</source>
        <translation>シナリオファイルがありません: %1</translation>
    </message>
    <message>
        <source>unknown language &apos;%1&apos; (en, de, ja, sv)</source>
        <translation>不明な言語 &apos;%1&apos; (en, de, ja, sv)</translation>
    </message>
    <message>
        <source>--screenshot needs --quit-after</source>
        <translation>--screenshot には --quit-after が必要です</translation>
    </message>
    <message>
        <source>What the stereo view shows: images, skin or motion.</source>
        <translation>ステレオビューの表示: images(画像)、skin(肌色)、motion(動き)。</translation>
    </message>
    <message>
        <source>The plot tab shown: steady or attention.</source>
        <translation>表示するグラフのタブ: steady(注視)または attention(注意獲得)。</translation>
    </message>
    <message>
        <source>--layer must be images, skin or motion</source>
        <translation>--layer は images、skin、motion のいずれかです</translation>
    </message>
    <message>
        <source>--plot must be steady or attention</source>
        <translation>--plot は steady または attention です</translation>
    </message>
    <message>
        <source>Where a scenario&apos;s gaze comes from: simulated (the sensor) or vision (the images).</source>
        <translation>シナリオの視線の取得元: simulated（センサー）または vision（画像）。</translation>
    </message>
    <message>
        <source>--gaze-source must be simulated or vision</source>
        <translation>--gaze-source は simulated または vision でなければなりません</translation>
    </message>
    <message>
        <source>A live session on this head file (its cameras, motors and zoom).</source>
        <translation>このヘッドファイルでライブセッション（カメラ、モーター、ズーム）。</translation>
    </message>
</context>
</TS>
